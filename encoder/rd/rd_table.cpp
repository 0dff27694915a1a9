#include "encoder/rd/rd_table.h"

#include <cstdio>
#include <map>

namespace wtex::encoder {

std::string rd_markdown_table(const RdSweep& sweep, const std::vector<double>& ratios) {
  std::string s = "| method |";
  for (double r : ratios) {
    char b[32];
    std::snprintf(b, sizeof b, " %g:1 |", r);
    s += b;
  }
  s += "\n|---|";
  for (size_t i = 0; i < ratios.size(); ++i) s += "---|";
  s += "\n";
  std::map<std::string, std::vector<const RdPoint*>> rows;
  std::vector<std::string> order;
  for (const RdPoint& p : sweep.points) {
    if (!rows.count(p.method)) order.push_back(p.method);
    rows[p.method].push_back(&p);
  }
  for (const std::string& m : order) {
    s += "| " + m + " |";
    for (double r : ratios) {
      const RdPoint* hit = nullptr;
      for (const RdPoint* p : rows[m])
        if (p->target_ratio == r || p->target_ratio == 0) hit = p;
      char b[96];
      if (!hit) std::snprintf(b, sizeof b, " |");
      else if (!hit->reached) std::snprintf(b, sizeof b, " unreachable |");
      else if (hit->target_ratio == 0) std::snprintf(b, sizeof b, " %.2f dB (fixed %.1f:1) |", hit->psnr_db, hit->ratio);
      else if (!hit->note.empty())  // reached with a smaller file than asked for (eigen-texture saturated)
        std::snprintf(b, sizeof b, " %.2f dB (all at %.3g:1) |", hit->psnr_db, hit->ratio);
      else if (hit->psnr_image_db) std::snprintf(b, sizeof b, " %.2f dB (image %.2f dB) |", hit->psnr_db, *hit->psnr_image_db);
      else std::snprintf(b, sizeof b, " %.2f dB |", hit->psnr_db);
      s += b;
    }
    s += "\n";
  }
  return s;
}

}  // namespace wtex::encoder
