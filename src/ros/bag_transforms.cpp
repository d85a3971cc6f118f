#include "foothold/ros/bag_transforms.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "ros/bag_file.h"
#include "ros/ros1_convert.h"

namespace foothold {

struct BagTransforms::Impl {
  explicit Impl(double cache_s) : buffer(cache_s) {}
  internal::ros1::TfBuffer buffer;
  std::size_t transforms = 0;
  std::size_t skipped = 0;
  std::set<std::string> frames;
};

namespace {

// tf2 takes "/odom" and "odom" for one frame when it stores a transform, but refuses a leading
// slash in a lookup: both are looked up without it.
std::string StripSlash(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

// Whether tf2 would store the transform: named, distinct frames, finite values and a unit
// quaternion (to tf2's 1e-5). tf2 logs to the console what it refuses; a library does not
// print, so what it would refuse is counted here and never handed to it.
bool Storable(const internal::ros1::Transform& t) {
  const std::string parent = StripSlash(t.parent);
  const std::string child = StripSlash(t.child);
  const double* p = t.translation;
  const double* q = t.rotation_xyzw;
  const double norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return !parent.empty() && !child.empty() && parent != child && std::isfinite(p[0]) &&
         std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(norm2) &&
         std::abs(norm2 - 1.0) <= 1e-5;
}

}  // namespace

BagTransforms BagTransforms::Read(const std::filesystem::path& path) {
  std::vector<internal::ros1::Transform> transforms;
  std::size_t skipped = 0;
  internal::ReadBag(path, [&](const internal::ros1::Bag& bag) {
    bag.ForEachTransform([&](const internal::ros1::Transform& t) {
      if (Storable(t)) {
        transforms.push_back(t);
      } else {
        ++skipped;
      }
    });
  });
  // tf2 also logs, and drops, a transform of a frame at a stamp it already holds
  // (TF_REPEATED_DATA) and one older than its cache keeps (TF_OLD_DATA). Repeats are dropped
  // here, and the cache spans the transforms' own stamps (a bag's record times can be months
  // from its header stamps), so every other transform is kept.
  std::set<std::pair<std::string, std::pair<std::uint32_t, std::uint32_t>>> seen;
  double first_s = 0.0;
  double last_s = 0.0;
  bool any = false;
  for (const internal::ros1::Transform& t : transforms) {
    if (t.is_static) continue;
    const double t_s = internal::ToBagStamp(t.stamp).seconds();
    first_s = any ? std::min(first_s, t_s) : t_s;
    last_s = any ? std::max(last_s, t_s) : t_s;
    any = true;
  }
  auto impl = std::make_unique<Impl>(last_s - first_s + 1.0);
  impl->skipped = skipped;
  for (const internal::ros1::Transform& t : transforms) {
    const bool repeated =
        !t.is_static && !seen.insert({StripSlash(t.child), {t.stamp.sec, t.stamp.nsec}}).second;
    if (repeated || !impl->buffer.Set(t)) {
      ++impl->skipped;
      continue;
    }
    ++impl->transforms;
    impl->frames.insert(StripSlash(t.parent));
    impl->frames.insert(StripSlash(t.child));
  }
  return BagTransforms(std::move(impl));
}

BagTransforms::BagTransforms(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagTransforms::BagTransforms(BagTransforms&&) noexcept = default;
BagTransforms& BagTransforms::operator=(BagTransforms&&) noexcept = default;
BagTransforms::~BagTransforms() = default;

std::size_t BagTransforms::size() const { return impl_->transforms; }

std::size_t BagTransforms::skipped() const { return impl_->skipped; }

std::vector<std::string> BagTransforms::frames() const {
  return {impl_->frames.begin(), impl_->frames.end()};
}

PoseLookup BagTransforms::Lookup(const std::string& target, const std::string& source,
                                 const BagStamp& stamp) const {
  PoseLookup out;
  internal::ros1::Transform t;
  if (!impl_->buffer.Lookup(StripSlash(target), StripSlash(source), {stamp.sec, stamp.nsec}, &t,
                            &out.error)) {
    return out;
  }
  out.X_TS = internal::ToPose(t);
  return out;
}

}  // namespace foothold
