#include "simulate/stats.h"

#include <cstdio>

namespace wtex::sim {

nlohmann::json SimulateStats::to_json() const {
  nlohmann::json j;
  j["rays"] = {{"primary", primary_rays.load()},
               {"shadow", shadow_rays.load()},
               {"interreflection", interreflection_rays.load()}};
  j["brdf_evaluations"] = {{"diffuse", diffuse_evaluations.load()}, {"specular", specular_evaluations.load()}};
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [k, v] : stage_seconds) t[k] = v;
  j["seconds"] = t;
  j["total_seconds"] = total_seconds;
  j["images"] = images;
  j["pixels"] = pixels;
  j["threads"] = threads;
  j["seed"] = seed;
  return j;
}

std::string SimulateStats::summary() const {
  std::string s;
  char buf[160];
  std::snprintf(buf, sizeof buf, "images: %llu, threads: %d, seed: %llu\n", static_cast<unsigned long long>(images),
                threads, static_cast<unsigned long long>(seed));
  s += buf;
  std::snprintf(buf, sizeof buf, "rays: primary %llu, shadow %llu, interreflection %llu\n",
                static_cast<unsigned long long>(primary_rays.load()), static_cast<unsigned long long>(shadow_rays.load()),
                static_cast<unsigned long long>(interreflection_rays.load()));
  s += buf;
  std::snprintf(buf, sizeof buf, "BRDF evaluations: diffuse %llu, specular %llu\n",
                static_cast<unsigned long long>(diffuse_evaluations.load()),
                static_cast<unsigned long long>(specular_evaluations.load()));
  s += buf;
  s += "time per stage (s):";
  for (const auto& [k, v] : stage_seconds) {
    std::snprintf(buf, sizeof buf, " %s %.3f,", k.c_str(), v);
    s += buf;
  }
  if (!stage_seconds.empty()) s.pop_back();
  std::snprintf(buf, sizeof buf, "\ntotal: %.3f s\n", total_seconds);
  s += buf;
  return s;
}

}  // namespace wtex::sim
