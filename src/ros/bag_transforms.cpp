#include "foothold/ros/bag_transforms.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <Eigen/Geometry>

#include "ros/bag_file.h"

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
  std::unique_ptr<Impl> impl;
  internal::ReadBag(path, [&impl](const internal::ros1::Bag& bag) {
    // The buffer keeps every transform of the bag: its cache spans the bag's record times, and
    // an hour more (header stamps may run ahead of or behind them).
    const double span_s = bag.messages() > 0 ? internal::ToBagStamp(bag.end_time()).seconds() -
                                                   internal::ToBagStamp(bag.begin_time()).seconds()
                                             : 0.0;
    impl = std::make_unique<Impl>(span_s + 3600.0);
    bag.ForEachTransform([&impl](const internal::ros1::Transform& t) {
      if (!Storable(t) || !impl->buffer.Set(t)) {
        ++impl->skipped;
        return;
      }
      ++impl->transforms;
      impl->frames.insert(StripSlash(t.parent));
      impl->frames.insert(StripSlash(t.child));
    });
  });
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
  const double* q = t.rotation_xyzw;
  const Eigen::Quaterniond q_TS(q[3], q[0], q[1], q[2]);
  out.X_TS =
      Pose::FromRotation(q_TS.normalized().toRotationMatrix(),
                         Eigen::Vector3d(t.translation[0], t.translation[1], t.translation[2]));
  return out;
}

}  // namespace foothold
