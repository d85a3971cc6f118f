// The library's one doorway to ROS 1 (internal). ROS 1's message headers do not compile as
// C++20 (their allocators use std::allocator<void>::rebind, which C++20 removed), so the files
// of src/ros/ros1/ are built as C++17 (CMakeLists.txt) and this header, which both sides
// include, holds only C++17 and plain types: no ROS type, no foothold header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace foothold::internal::ros1 {

/// A rosbag error (not a bag, unreadable, corrupt): rosbag's message.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Stamp {
  std::uint32_t sec = 0;
  std::uint32_t nsec = 0;
};

struct Field {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 0;
};

/// A sensor_msgs/PointCloud2, copied out of its message.
struct Cloud {
  bool instantiated = false;  ///< false: the message did not deserialize as a PointCloud2.
  std::string md5sum;
  Stamp bag_time;
  Stamp stamp;
  std::string frame_id;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::vector<Field> fields;
  bool is_bigendian = false;
  bool is_dense = false;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  std::vector<std::uint8_t> data;
};

/// One geometry_msgs/TransformStamped of /tf or /tf_static: X_parent,child.
struct Transform {
  std::string parent;
  std::string child;
  Stamp stamp;
  double translation[3] = {0, 0, 0};
  double rotation_xyzw[4] = {0, 0, 0, 1};
  bool is_static = false;
};

struct Connection {
  std::string topic;
  std::string type;
};

/// A bag opened for reading (rosbag::Bag).
class Bag {
 public:
  /// @throws BagError with rosbag's message.
  explicit Bag(const std::string& path);
  ~Bag();
  Bag(const Bag&) = delete;
  Bag& operator=(const Bag&) = delete;

  std::uint64_t size_bytes() const;
  std::uint32_t version() const;  ///< 100 * major + minor.
  std::size_t messages() const;
  Stamp begin_time() const;
  Stamp end_time() const;
  std::vector<Connection> connections() const;
  std::size_t Count(const std::string& topic) const;
  /// Visits the topic's messages in bag order: `want(index)` says whether message `index` is
  /// deserialized and passed to `visit`. @throws BagError.
  void ForEachCloud(const std::string& topic, const std::function<bool(std::size_t)>& want,
                    const std::function<void(std::size_t, Cloud&)>& visit) const;
  /// Visits every transform of /tf_static, then of /tf. @throws BagError.
  void ForEachTransform(const std::function<void(const Transform&)>& visit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// tf2::BufferCore.
class TfBuffer {
 public:
  explicit TfBuffer(double cache_s);
  ~TfBuffer();
  TfBuffer(const TfBuffer&) = delete;
  TfBuffer& operator=(const TfBuffer&) = delete;
  /// setTransform; whether tf2 stored it.
  bool Set(const Transform& t);
  /// lookupTransform(target, source, stamp): true and `out` (X_target,source), or false and
  /// tf2's reason in `error`.
  bool Lookup(const std::string& target, const std::string& source, const Stamp& stamp,
              Transform* out, std::string* error) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold::internal::ros1
