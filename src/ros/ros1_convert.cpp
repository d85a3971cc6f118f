#include "ros/ros1_convert.h"

#include <Eigen/Geometry>

namespace foothold::internal {

std::vector<PointCloud2Field> ToPointCloud2Fields(const std::vector<ros1::Field>& fields) {
  std::vector<PointCloud2Field> out;
  out.reserve(fields.size());
  for (const ros1::Field& f : fields) out.push_back({f.name, f.offset, f.datatype, f.count});
  return out;
}

PointCloud2Message ToPointCloud2Message(const ros1::Cloud& cloud) {
  PointCloud2Message message;
  message.height = cloud.height;
  message.width = cloud.width;
  message.fields = ToPointCloud2Fields(cloud.fields);
  message.is_bigendian = cloud.is_bigendian;
  message.point_step = cloud.point_step;
  message.row_step = cloud.row_step;
  message.data = cloud.data;
  return message;
}

Pose ToPose(const ros1::Transform& t) {
  const double* q = t.rotation_xyzw;
  const Eigen::Quaterniond q_PC(q[3], q[0], q[1], q[2]);
  return Pose::FromRotation(q_PC.normalized().toRotationMatrix(),
                            Eigen::Vector3d(t.translation[0], t.translation[1], t.translation[2]));
}

}  // namespace foothold::internal
