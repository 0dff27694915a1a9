#include "common/raycast/raycaster.h"

#include <limits>
#include <string>

#include <embree3/rtcore.h>

namespace wtex::raycast {

struct Raycaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {
// Embree's error code as ours: memory that ran out is OutOfMemory (the
// input is fine; the machine is short of memory), the rest Unsupported.
Error embree_error(const std::string& what, RTCError e) {
  const char* name = "unknown error";
  switch (e) {
    case RTC_ERROR_NONE: name = "no error code"; break;
    case RTC_ERROR_UNKNOWN: name = "RTC_ERROR_UNKNOWN"; break;
    case RTC_ERROR_INVALID_ARGUMENT: name = "RTC_ERROR_INVALID_ARGUMENT"; break;
    case RTC_ERROR_INVALID_OPERATION: name = "RTC_ERROR_INVALID_OPERATION"; break;
    case RTC_ERROR_OUT_OF_MEMORY: name = "RTC_ERROR_OUT_OF_MEMORY"; break;
    case RTC_ERROR_UNSUPPORTED_CPU: name = "RTC_ERROR_UNSUPPORTED_CPU"; break;
    case RTC_ERROR_CANCELLED: name = "RTC_ERROR_CANCELLED"; break;
  }
  return make_error(e == RTC_ERROR_OUT_OF_MEMORY ? ErrorCode::OutOfMemory : ErrorCode::Unsupported,
                    "Embree: " + what + " (" + name + ")");
}
}  // namespace

Raycaster::Raycaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Raycaster::Raycaster(Raycaster&&) noexcept = default;
Raycaster& Raycaster::operator=(Raycaster&&) noexcept = default;
Raycaster::~Raycaster() = default;

Result<Raycaster> Raycaster::build(const Mesh& mesh) {
  auto impl = std::make_unique<Impl>();
  impl->device = rtcNewDevice(nullptr);
  // Without a device the error is the thread's, read with a null device.
  if (!impl->device) return embree_error("rtcNewDevice failed", rtcGetDeviceError(nullptr));
  impl->scene = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* verts = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), mesh.vertex_count()));
  auto* tris = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(uint32_t), mesh.triangle_count()));
  if (!verts || !tris) {
    rtcReleaseGeometry(geom);
    return embree_error("could not allocate geometry buffers", rtcGetDeviceError(impl->device));
  }
  for (size_t i = 0; i < mesh.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) verts[3 * i + static_cast<size_t>(k)] = mesh.positions[i][k];
  for (size_t i = 0; i < mesh.indices.size(); ++i) tris[i] = mesh.indices[i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl->scene);
  const RTCError err = rtcGetDeviceError(impl->device);
  if (err != RTC_ERROR_NONE) return embree_error("scene build failed", err);
  return Raycaster(std::move(impl));
}

namespace {
RTCRay make_ray(const glm::vec3& o, const glm::vec3& d, float t_near, float t_far) {
  RTCRay r{};
  r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
  r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
  r.tnear = t_near;
  r.tfar = t_far;
  r.mask = std::numeric_limits<unsigned>::max();
  r.flags = 0;
  r.time = 0;
  return r;
}
}  // namespace

RayHit Raycaster::intersect(const glm::vec3& origin, const glm::vec3& dir, float t_near, float t_far) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray = make_ray(origin, dir, t_near, t_far);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.triangle = rh.hit.primID;
  out.b1 = rh.hit.u;
  out.b2 = rh.hit.v;
  out.t = rh.ray.tfar;
  return out;
}

bool Raycaster::occluded(const glm::vec3& origin, const glm::vec3& dir, float t_near, float t_far) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = make_ray(origin, dir, t_near, t_far);
  rtcOccluded1(impl_->scene, &ctx, &r);
  // Embree sets tfar to -inf when the ray is occluded.
  return r.tfar < 0.0f;
}

}  // namespace wtex::raycast
