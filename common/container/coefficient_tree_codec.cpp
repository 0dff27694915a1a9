#include "common/container/coefficient_tree_codec.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "common/container/binary_range_coder.h"
#include "common/container/byte_io.h"
#include "common/container/entry_order.h"
#include "common/container/limits.h"

namespace wtex::container {

// One coefficient of the face being written: its position per tensor axis.
struct TreeItem {
  uint16_t coord[kMaxRank];  // axis lengths are at most 2^16
  int32_t value;
  uint8_t channel;
};

namespace {

constexpr int kBandCap = 6;       // coarser bands than this share a context
constexpr int kMixedBand = 7;     // a node that spans several bands of an axis
constexpr int kUnaryMagnitudes = 14;  // |value| 1..14 in unary, larger ones escape
constexpr int kVolumeClasses = 33;    // ceil(log2(volume)) of a node, volume <= 2^32
constexpr int kFaceExponents = 32;    // face gaps below 2^32
constexpr int kEscapeExponents = 31;  // escaped magnitudes below 2^31

struct Box {
  uint32_t lo[kMaxRank];
  uint32_t hi[kMaxRank];
};

}  // namespace

// The contexts and the tensor's shape; writer and reader build it alike.
struct TreeModel {
  uint32_t rank = 0, channels = 0;
  uint32_t lengths[kMaxRank] = {};
  int levels[kMaxRank] = {};
  IndexLayout layout;
  uint32_t mask_values = 1;  // 2^(channels − 1): the masks of the other channels a context sees
  std::vector<AdaptiveBit> node, root, has_entries, face_exponent, scale_same, magnitude, escape, sign;

  TreeModel(const std::vector<CoefficientAxis>& axes, const IndexLayout& l, uint32_t c) : layout(l) {
    rank = static_cast<uint32_t>(axes.size());
    channels = c;
    for (uint32_t d = 0; d < rank; ++d) {
      lengths[d] = axes[d].length, levels[d] = axes[d].levels;
      bands[d] = band_table(lengths[d], levels[d]);
    }
    mask_values = 1u << (channels - 1);
    node.resize(size_t{channels} * mask_values * mask_values * kVolumeClasses * 8 * 8 * 2);
    root.resize(size_t{channels} * mask_values);
    has_entries.resize(channels);
    face_exponent.resize(kFaceExponents);
    scale_same.resize(1);
    magnitude.resize(size_t{channels} * 7 * 7 * 6 * 4 * kUnaryMagnitudes);
    escape.resize(size_t{channels} * kEscapeExponents);
    sign.resize(size_t{channels} * 3);
  }

  // Band of coordinate p on axis d in the wavelet's in-place layout:
  // 0 for the approximation, then one per detail level, coarse first
  // (capped at kBandCap). A table per axis: the walk asks for it at every node.
  std::vector<uint8_t> bands[kMaxRank];
  int band(int d, uint32_t p) const { return bands[d][p]; }
  static std::vector<uint8_t> band_table(uint32_t length, int levels) {
    std::vector<uint8_t> t(length);
    const uint32_t approx = length >> levels;  // >= 1: lengths are multiples of 2^levels
    for (uint32_t p = 0; p < length; ++p) {
      int b = 0;
      if (p >= approx) {
        b = 1;
        while (b < kBandCap && p >= (uint64_t{approx} << b)) ++b;
      }
      t[p] = static_cast<uint8_t>(b);
    }
    return t;
  }
  int range_band(int d, uint32_t lo, uint32_t hi) const {
    const int b = band(d, lo);
    return band(d, hi - 1) == b ? b : kMixedBand;
  }
  // The node class of a box: the spatial (x, y) band and the sampling band.
  void box_bands(const Box& b, int& spatial, int& sampling) const {
    const int bx = range_band(0, b.lo[0], b.hi[0]), by = range_band(1, b.lo[1], b.hi[1]);
    spatial = bx == kMixedBand || by == kMixedBand ? kMixedBand : std::max(bx, by);
    sampling = 0;
    for (uint32_t d = 2; d < rank; ++d) {
      const int bs = range_band(static_cast<int>(d), b.lo[d], b.hi[d]);
      sampling = bs == kMixedBand || sampling == kMixedBand ? kMixedBand : std::max(sampling, bs);
    }
  }
  AdaptiveBit& node_bit(uint32_t c, uint32_t below, uint32_t above, int volume_class, int spatial, int sampling,
                        int second) {
    size_t i = ((size_t{c} * mask_values + below) * mask_values + above) * kVolumeClasses + volume_class;
    i = ((i * 8 + spatial) * 8 + sampling) * 2 + second;
    return node[i];
  }
  AdaptiveBit* magnitude_bits(uint32_t c, int spatial, int sampling, int previous, int others) {
    return &magnitude[((((size_t{c} * 7 + spatial) * 7 + sampling) * 6 + previous) * 4 + others) * kUnaryMagnitudes];
  }
  uint32_t packed_index(const Box& b) const {
    uint64_t sample = 0;
    for (uint32_t d = 2; d < rank; ++d) sample = sample * lengths[d] + b.lo[d];  // row-major, last axis fastest
    return pack_index(layout, b.lo[0], b.lo[1], static_cast<uint32_t>(sample));
  }
};

namespace {

uint64_t box_volume(const TreeModel& m, const Box& b) {
  uint64_t v = 1;
  for (uint32_t d = 0; d < m.rank; ++d) v *= b.hi[d] - b.lo[d];  // <= 2^32: the packed index holds every position
  return v;
}

// A node's two halves, and (for the writer) the channels present in each.
template <class Range>
struct Split {
  Range halves[2];
  uint32_t masks[2] = {0, 0};
};

// The writer's side of a coding step: the true symbol is known and coded.
struct EncodeSide {
  RangeEncoder& coder;
  struct Range {
    size_t begin = 0, end = 0;
  };
  std::vector<TreeItem>& items;
  int bit(AdaptiveBit& context, int truth) {
    coder.encode(context, truth);
    return truth;
  }
  uint64_t direct(uint64_t truth, int count) {
    if (count > 0) coder.encode_direct(static_cast<uint32_t>(truth), count);
    return truth;
  }
  // Splits r by axis d at mid, the items below mid first, and gives the
  // channels present in each half: one pass over the node's items.
  Split<Range> split(Range r, uint32_t d, uint32_t mid) {
    Split<Range> out;
    size_t lo = r.begin, hi = r.end;
    while (lo < hi) {
      if (items[lo].coord[d] < mid) {
        out.masks[0] |= 1u << items[lo].channel;
        ++lo;
      } else {
        --hi;
        out.masks[1] |= 1u << items[lo].channel;
        std::swap(items[lo], items[hi]);
      }
    }
    out.halves[0] = Range{r.begin, lo};
    out.halves[1] = Range{lo, r.end};
    return out;
  }
  int32_t value_at(Range r, uint32_t c) const {
    for (size_t i = r.begin; i < r.end; ++i)
      if (items[i].channel == c) return items[i].value;
    return 0;
  }
  void emit(uint32_t, const TreeModel&, const Box&, int32_t) {}
  bool failed() const { return false; }
};

// The reader's side: symbols come from the stream, leaves become entries.
struct DecodeSide {
  RangeDecoder& coder;
  struct Range {};
  std::vector<EntryRecord>* per_channel = nullptr;  // the face's entries, one vector per channel
  uint64_t entries_left = 0;
  std::string error;
  int bit(AdaptiveBit& context, int) { return coder.decode(context); }
  uint64_t direct(uint64_t, int count) { return count > 0 ? coder.decode_direct(count) : 0; }
  Split<Range> split(Range, uint32_t, uint32_t) { return {}; }
  int32_t value_at(Range, uint32_t) const { return 0; }
  void emit(uint32_t c, const TreeModel& m, const Box& b, int32_t v) {
    if (entries_left == 0) {
      if (error.empty()) error = "the stream holds more entries than the header declares";
      return;
    }
    --entries_left;
    per_channel[c].push_back(EntryRecord{m.packed_index(b), std::bit_cast<uint32_t>(v)});
  }
  bool failed() const { return !error.empty() || coder.overrun(); }
};

// u >= 1 as an Elias-gamma code: the exponent in unary, each of its
// decisions in its own context, then the bits below the leading one.
template <class Side>
uint64_t code_gamma(Side& side, AdaptiveBit* exponent_bits, int max_exponent, uint64_t truth) {
  const int nb = truth ? static_cast<int>(std::bit_width(truth)) - 1 : 0;
  int e = 0;
  while (e < max_exponent && side.bit(exponent_bits[e], e < nb)) ++e;
  const uint64_t low = side.direct(truth & ((uint64_t{1} << nb) - 1), e);
  return (uint64_t{1} << e) | low;
}

// 0 (none), 1, 2, 3-4, 5-8, 9 and above.
int magnitude_class(uint64_t magnitude) {
  return magnitude <= 2 ? static_cast<int>(magnitude) : magnitude <= 4 ? 3 : magnitude <= 8 ? 4 : 5;
}

// One nonzero value: magnitude in unary up to 14, a gamma-coded escape
// above, then the sign; contexts from the previous channel at this place.
// Returns the magnitude (the reader checks it fits) and sets `negative`.
template <class Side>
uint64_t code_value(Side& side, TreeModel& m, uint32_t c, int spatial, int sampling, uint64_t previous_magnitude,
                    int previous_sign, int others, int32_t truth, bool& negative) {
  const uint64_t truth_magnitude = truth < 0 ? uint64_t{0} - static_cast<uint64_t>(int64_t{truth}) : uint64_t(truth);
  AdaptiveBit* unary = m.magnitude_bits(c, spatial, sampling, magnitude_class(previous_magnitude), others);
  uint64_t magnitude = 1;
  while (magnitude <= kUnaryMagnitudes && side.bit(unary[magnitude - 1], truth_magnitude > magnitude)) ++magnitude;
  if (magnitude > kUnaryMagnitudes)  // every unary step said "larger": >= 15
    magnitude = kUnaryMagnitudes + code_gamma(side, &m.escape[size_t{c} * kEscapeExponents], kEscapeExponents - 1,
                                              truth_magnitude - kUnaryMagnitudes);
  negative = side.bit(m.sign[size_t{c} * 3 + previous_sign], truth < 0) != 0;
  return magnitude;
}

template <class Side>
class TreeWalk {
 public:
  TreeWalk(Side& side, TreeModel& model) : side_(side), m_(model) {}

  void node(typename Side::Range r, const Box& box, uint32_t active) {
    if (side_.failed()) return;
    const uint64_t volume = box_volume(m_, box);
    if (volume == 1) return leaf(r, box, active);
    uint32_t d = 0;  // the longest axis, later axes first on ties: halving it keeps subbands apart
    for (uint32_t k = 1; k < m_.rank; ++k)
      if (box.hi[k] - box.lo[k] >= box.hi[d] - box.lo[d]) d = k;
    const uint32_t mid = box.lo[d] + (box.hi[d] - box.lo[d]) / 2;
    Box half[2] = {box, box};
    half[0].hi[d] = mid;
    half[1].lo[d] = mid;
    const auto split = side_.split(r, d, mid);
    const uint32_t* truth = split.masks;
    uint32_t flags[2] = {0, 0};
    for (int h = 0; h < 2; ++h) {
      // The half's volume: the node's, with axis d's extent replaced (extents are >= 1).
      const uint64_t half_volume = volume / (box.hi[d] - box.lo[d]) * (half[h].hi[d] - half[h].lo[d]);
      const int volume_class = static_cast<int>(std::bit_width(half_volume - 1));
      int spatial = 0, sampling = 0;
      m_.box_bands(half[h], spatial, sampling);
      for (uint32_t c = 0; c < m_.channels; ++c) {
        if (!(active >> c & 1u)) continue;
        // A channel present in the node but not in its first half is in the second.
        if (h == 1 && !(flags[0] >> c & 1u)) {
          flags[1] |= 1u << c;
          continue;
        }
        AdaptiveBit& bit = m_.node_bit(c, flags[h] & ((1u << c) - 1), active >> (c + 1), volume_class, spatial,
                                       sampling, h);
        flags[h] |= static_cast<uint32_t>(side_.bit(bit, static_cast<int>(truth[h] >> c & 1u))) << c;
      }
    }
    if (flags[0]) node(split.halves[0], half[0], flags[0]);
    if (flags[1]) node(split.halves[1], half[1], flags[1]);
  }

 private:
  void leaf(typename Side::Range r, const Box& box, uint32_t active) {
    int spatial = std::max(m_.band(0, box.lo[0]), m_.band(1, box.lo[1]));
    int sampling = 0;
    for (uint32_t d = 2; d < m_.rank; ++d) sampling = std::max(sampling, m_.band(static_cast<int>(d), box.lo[d]));
    uint64_t previous_magnitude = 0;
    int previous_sign = 0;
    for (uint32_t c = 0; c < m_.channels; ++c) {
      if (!(active >> c & 1u)) continue;
      bool negative = false;
      const uint64_t magnitude = code_value(side_, m_, c, spatial, sampling, previous_magnitude, previous_sign,
                                            std::min(3, std::popcount(active) - 1), side_.value_at(r, c), negative);
      if (magnitude > static_cast<uint64_t>(INT32_MAX)) {
        fail("a value does not fit 32 bits");
        return;
      }
      const int32_t v = static_cast<int32_t>(magnitude);
      side_.emit(c, m_, box, negative ? -v : v);
      previous_magnitude = magnitude;
      previous_sign = negative ? 2 : 1;
    }
  }
  void fail(const char* what) {
    if constexpr (requires { side_.error; })
      if (side_.error.empty()) side_.error = what;
  }
  Side& side_;
  TreeModel& m_;
};

Box whole_tensor(const TreeModel& m) {
  Box b{};
  for (uint32_t d = 0; d < m.rank; ++d) b.lo[d] = 0, b.hi[d] = m.lengths[d];
  return b;
}

// A face's head: the gap to the previous face, which channels have a
// block, each block's scale and whether it holds entries.
struct FaceHead {
  uint64_t face = 0;
  uint32_t blocks = 0;  // channel mask
  uint32_t scale_bits[limits::kMaxChannels] = {};
  uint32_t nonempty = 0;  // channel mask
};

template <class Side>
void code_face_head(Side& side, TreeModel& m, int64_t previous_face, uint32_t& previous_scale_bits, FaceHead& h) {
  const uint64_t gap = h.face - static_cast<uint64_t>(previous_face + 1);
  h.face = static_cast<uint64_t>(previous_face + 1) +
           code_gamma(side, m.face_exponent.data(), kFaceExponents, gap + 1) - 1;
  uint32_t blocks = 0;
  for (uint32_t c = 0; c < m.channels; ++c)
    blocks |= static_cast<uint32_t>(side.bit(m.root[size_t{c} * m.mask_values + (blocks & ((1u << c) - 1))],
                                             static_cast<int>(h.blocks >> c & 1u)))
              << c;
  h.blocks = blocks;
  uint32_t nonempty = 0;
  for (uint32_t c = 0; c < m.channels; ++c) {
    if (!(blocks >> c & 1u)) continue;
    const bool same = side.bit(m.scale_same[0], h.scale_bits[c] == previous_scale_bits) != 0;
    h.scale_bits[c] = same ? previous_scale_bits : static_cast<uint32_t>(side.direct(h.scale_bits[c], 32));
    previous_scale_bits = h.scale_bits[c];
    nonempty |= static_cast<uint32_t>(side.bit(m.has_entries[c], static_cast<int>(h.nonempty >> c & 1u))) << c;
  }
  h.nonempty = nonempty;
}

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

}  // namespace

// ------------------------------------------------------------------ writer

TreeStreamWriter::TreeStreamWriter(const std::vector<CoefficientAxis>& axes, const IndexLayout& layout,
                                   uint32_t channels)
    : model_(std::make_unique<TreeModel>(axes, layout, channels)) {}
TreeStreamWriter::~TreeStreamWriter() = default;
TreeStreamWriter::TreeStreamWriter(TreeStreamWriter&&) noexcept = default;
TreeStreamWriter& TreeStreamWriter::operator=(TreeStreamWriter&&) noexcept = default;

void TreeStreamWriter::add_block(const BlockRecord& b, std::span<const EntryRecord> entries) {
  if (!face_blocks_.empty() && face_blocks_.front().face != b.face) flush_face();
  face_blocks_.push_back(b);
  const TreeModel& m = *model_;
  for (const EntryRecord& e : entries) {
    TreeItem t{};
    const UnpackedIndex u = unpack_index(m.layout, e.index);
    t.coord[0] = static_cast<uint16_t>(u.x), t.coord[1] = static_cast<uint16_t>(u.y);
    uint32_t sample = u.sample;
    for (uint32_t d = m.rank; d-- > 2;)
      t.coord[d] = static_cast<uint16_t>(sample % m.lengths[d]), sample /= m.lengths[d];
    t.channel = static_cast<uint8_t>(b.channel);  // < channels <= 4: the writer checked
    t.value = std::bit_cast<int32_t>(e.value_bits);
    items_.push_back(t);
  }
}

void TreeStreamWriter::flush_face() {
  if (face_blocks_.empty()) return;
  TreeModel& m = *model_;
  FaceHead h;
  h.face = face_blocks_.front().face;
  for (const BlockRecord& b : face_blocks_) {
    h.blocks |= 1u << b.channel;
    std::memcpy(&h.scale_bits[b.channel], &b.scale, 4);
    if (b.entry_count > 0) h.nonempty |= 1u << b.channel;
  }
  EncodeSide side{*coder_, items_};
  code_face_head(side, m, previous_face_, previous_scale_bits_, h);
  if (h.nonempty) TreeWalk<EncodeSide>(side, m).node(EncodeSide::Range{0, items_.size()}, whole_tensor(m), h.nonempty);
  previous_face_ = face_blocks_.front().face;
  face_blocks_.clear();
  items_.clear();
}

std::vector<uint8_t> TreeStreamWriter::finish() {
  flush_face();
  return coder_->finish();
}

// ------------------------------------------------------------------ reader

Result<ExpandedCoefficients> expand_tree_stream(std::span<const uint8_t> stream,
                                                const std::vector<CoefficientAxis>& axes, const IndexLayout& layout,
                                                uint32_t channels, uint32_t block_count, uint64_t entry_count,
                                                const std::string& where) {
  TreeModel m(axes, layout, channels);
  RangeDecoder coder(stream);
  if (!coder.valid_start()) return bad(ErrorCode::InvalidData, where, "context-coded stream does not start with 0");
  std::vector<BlockRecord> blocks;
  std::vector<EntryRecord> entries;
  std::vector<EntryRecord> per_channel[limits::kMaxChannels];
  DecodeSide side{coder, per_channel, entry_count, {}};
  int64_t previous_face = -1;
  uint32_t previous_scale_bits = 0;
  while (blocks.size() < block_count) {
    FaceHead h;
    code_face_head(side, m, previous_face, previous_scale_bits, h);
    if (coder.overrun()) break;
    const std::string at = "face " + std::to_string(h.face) + ": ";
    if (h.face > UINT32_MAX) return bad(ErrorCode::InvalidData, where, at + "face index is above 32 bits");
    if (h.blocks == 0) return bad(ErrorCode::InvalidData, where, at + "a face is listed without blocks");
    if (blocks.size() + static_cast<size_t>(std::popcount(h.blocks)) > block_count)
      return bad(ErrorCode::InvalidData, where, "the stream holds more blocks than the " +
                                                    std::to_string(block_count) + " the header declares");
    if (h.nonempty) TreeWalk<DecodeSide>(side, m).node(DecodeSide::Range{}, whole_tensor(m), h.nonempty);
    if (!side.error.empty()) return bad(ErrorCode::InvalidData, where, at + side.error);
    if (coder.overrun()) break;
    for (uint32_t c = 0; c < channels; ++c) {
      if (!(h.blocks >> c & 1u)) continue;
      std::vector<EntryRecord>& mine = per_channel[c];
      if (((h.nonempty >> c) & 1u) && mine.empty())
        return bad(ErrorCode::InvalidData, where, at + "a block said to hold entries has none");
      float scale = 0;
      std::memcpy(&scale, &h.scale_bits[c], 4);
      blocks.push_back(BlockRecord{static_cast<uint32_t>(h.face), c, entries.size(), static_cast<uint32_t>(mine.size()),
                                   scale, 0});
      // Stored order: descending |value|, ties by ascending index (it sorts
      // the tree's order itself).
      order_by_magnitude(mine);
      entries.insert(entries.end(), mine.begin(), mine.end());
      mine.clear();
    }
    previous_face = static_cast<int64_t>(h.face);
  }
  if (coder.overrun()) return bad(ErrorCode::Truncated, where, "context-coded stream ends early");
  if (entries.size() != entry_count)
    return bad(ErrorCode::InvalidData, where, "blocks hold " + std::to_string(entries.size()) +
                                                  " entries, the header declares " + std::to_string(entry_count));
  if (!coder.at_end()) return bad(ErrorCode::InvalidData, where, "bytes follow the context-coded stream");
  ExpandedCoefficients out;
  out.entries_offset = align_up(uint64_t{block_count} * sizeof(BlockRecord), kArrayAlignment);
  out.bytes.assign(out.entries_offset + entry_count * sizeof(EntryRecord), 0);
  // std::copy, not memcpy: an empty vector's data() may be null, which
  // memcpy must not be given even for 0 bytes.
  std::copy(reinterpret_cast<const uint8_t*>(blocks.data()),
            reinterpret_cast<const uint8_t*>(blocks.data() + blocks.size()), out.bytes.begin());
  std::copy(reinterpret_cast<const uint8_t*>(entries.data()),
            reinterpret_cast<const uint8_t*>(entries.data() + entries.size()),
            out.bytes.begin() + static_cast<std::ptrdiff_t>(out.entries_offset));
  return out;
}

}  // namespace wtex::container
