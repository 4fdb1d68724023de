// Tracks from code into a clip (see clip_builder.h).
#include "runtime/animation/clip_builder.h"

#include <algorithm>

namespace facet {
namespace {

const char* path_name(AnimationPath path) {
  switch (path) {
    case AnimationPath::translation: return "translation";
    case AnimationPath::rotation: return "rotation";
    case AnimationPath::scale: return "scale";
    case AnimationPath::weights: return "weights";
  }
  return "?";
}

// Catmull-Rom tangents (units per second) at each key of values laid out
// `components` a key, the phantom end points giving the end intervals' slopes.
std::vector<float> catmull_rom_tangents(const std::vector<double>& t, const std::vector<float>& v, std::uint32_t c) {
  const std::size_t n = t.size();
  std::vector<float> out(v.size(), 0.0f);
  if (n < 2) return out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    const double dt = t[b] - t[a];
    for (std::uint32_t i = 0; i < c; ++i) out[k * c + i] = float((double(v[b * c + i]) - double(v[a * c + i])) / dt);
  }
  return out;
}

}  // namespace

void ClipBuilder::add(std::uint32_t node, AnimationPath path, std::vector<double> seconds, std::vector<float> values,
                      std::uint32_t components, Interpolation interpolation) {
  const std::string track = std::string(path_name(path)) + " of node " + std::to_string(node);
  if (!error_.empty()) return;
  if (seconds.empty()) {
    error_ = track + ": no keys";
    return;
  }
  AnimationSampler s;
  s.components = components;
  s.interpolation = interpolation;
  for (double sec : seconds) {
    const Ticks t = ticks_from_seconds(sec);
    if (!s.times.empty() && t <= s.times.back()) {
      error_ = track + ": key times must increase (" + std::to_string(sec) + " s, in ticks " + std::to_string(t) +
               ", is not after " + std::to_string(s.times.back()) + ")";
      return;
    }
    s.times.push_back(t);
  }
  if (interpolation == Interpolation::cubic_spline) {
    const std::vector<float> tangents = catmull_rom_tangents(seconds, values, components);
    for (std::size_t k = 0; k < seconds.size(); ++k)
      for (const std::vector<float>* group : {&tangents, static_cast<const std::vector<float>*>(&values), &tangents})
        s.values.insert(s.values.end(), group->begin() + std::ptrdiff_t(k * components),
                        group->begin() + std::ptrdiff_t((k + 1) * components));
  } else {
    s.values = std::move(values);
  }
  clip_.channels.push_back({node, path, std::uint32_t(clip_.samplers.size())});
  clip_.samplers.push_back(std::move(s));
}

ClipBuilder& ClipBuilder::translation(std::uint32_t node, std::span<const Vec3Key> keys, Interpolation i) {
  std::vector<double> t;
  std::vector<float> v;
  for (const Vec3Key& k : keys) t.push_back(k.seconds), v.insert(v.end(), {k.value.x, k.value.y, k.value.z});
  add(node, AnimationPath::translation, std::move(t), std::move(v), 3, i);
  return *this;
}

ClipBuilder& ClipBuilder::scale(std::uint32_t node, std::span<const Vec3Key> keys, Interpolation i) {
  std::vector<double> t;
  std::vector<float> v;
  for (const Vec3Key& k : keys) t.push_back(k.seconds), v.insert(v.end(), {k.value.x, k.value.y, k.value.z});
  add(node, AnimationPath::scale, std::move(t), std::move(v), 3, i);
  return *this;
}

ClipBuilder& ClipBuilder::rotation(std::uint32_t node, std::span<const RotationKey> keys, Interpolation i) {
  std::vector<double> t;
  std::vector<float> v;
  for (const RotationKey& k : keys)
    t.push_back(k.seconds), v.insert(v.end(), {k.value.x, k.value.y, k.value.z, k.value.w});
  add(node, AnimationPath::rotation, std::move(t), std::move(v), 4, i);
  return *this;
}

ClipBuilder& ClipBuilder::weights(std::uint32_t node, std::span<const WeightsKey> keys, Interpolation i) {
  std::vector<double> t;
  std::vector<float> v;
  const std::size_t count = keys.empty() ? 0 : keys[0].weights.size();
  for (const WeightsKey& k : keys) {
    if (k.weights.size() != count || count == 0) {
      if (error_.empty())
        error_ = "weights of node " + std::to_string(node) + ": every key needs the same, non-zero count";
      return *this;
    }
    t.push_back(k.seconds);
    v.insert(v.end(), k.weights.begin(), k.weights.end());
  }
  add(node, AnimationPath::weights, std::move(t), std::move(v), std::uint32_t(count), i);
  return *this;
}

Result<AnimationClip> ClipBuilder::build() const {
  const std::string name = clip_.name.empty() ? "clip" : "clip '" + clip_.name + "'";
  if (!error_.empty()) return make_error(ErrorCode::bad_format, name + ": " + error_);
  AnimationClip clip = clip_;
  bool first = true;
  for (const AnimationSampler& s : clip.samplers) {
    clip.start = first ? s.times.front() : std::min(clip.start, s.times.front());
    clip.duration = first ? s.times.back() : std::max(clip.duration, s.times.back());
    first = false;
  }
  return clip;
}

}  // namespace facet
