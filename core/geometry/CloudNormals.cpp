#include "core/geometry/CloudNormals.h"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <algorithm>

namespace adarpg {

void estimateNormals(PartCloud& c, int neighbours) {
  c.normals.clear();
  if (c.points.empty()) return;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(c.points.size());
  for (const auto& p : c.points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : c.points) sum += p.cast<double>();
  const Eigen::Vector3f centroid = (sum / double(c.points.size())).cast<float>();
  pcl::PointCloud<pcl::Normal> normals;
  if (c.points.size() >= 3) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    ne.setKSearch(static_cast<int>(std::min<std::size_t>(std::size_t(std::max(3, neighbours)), cloud->size())));
    if (c.viewpoint) ne.setViewPoint(c.viewpoint->x(), c.viewpoint->y(), c.viewpoint->z());
    ne.compute(normals);
  }
  c.normals.reserve(c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const Eigen::Vector3f& p = c.points[i];
    Eigen::Vector3f n = i < normals.size()
                            ? Eigen::Vector3f(normals[i].normal_x, normals[i].normal_y, normals[i].normal_z)
                            : Eigen::Vector3f::Zero();
    const Eigen::Vector3f away = c.viewpoint ? Eigen::Vector3f(*c.viewpoint - p) : Eigen::Vector3f(p - centroid);
    if (!n.allFinite() || n.norm() < 1e-6f)
      n = away; // degenerate neighbourhood: face the camera (or outward)
    else if (!c.viewpoint && n.dot(away) < 0)
      n = -n;
    c.normals.push_back(n.norm() > 1e-9f ? n.normalized() : Eigen::Vector3f::UnitZ());
  }
}

} // namespace adarpg
