#include "core/geometry/PartCloud.h"
#include "core/common/Error.h"
#include "core/geometry/CloudNormals.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cmath>

namespace adarpg {

Eigen::Vector3d backProjectPixel(const Frame& frame, double u, double v, double depth) {
  const auto& K = frame.K;
  Eigen::Vector3d pc((u + 0.5 - K.cx) / K.fx * depth, (v + 0.5 - K.cy) / K.fy * depth, depth);
  return frame.T_world_cam * pc;
}

PartCloud backProject(const Frame& frame, const Mask& mask, const PartCloudParams& params) {
  if (mask.width != frame.width || mask.height != frame.height)
    throw Error("lift", "the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                            " but the frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height));
  if (frame.K.fx <= 0 || frame.K.fy <= 0) throw Error("lift", "the frame has no valid intrinsics");
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::size_t masked = 0, robot = 0;
  const bool self = frame.selfMask.size() == frame.depth.size();
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const auto i = static_cast<std::size_t>(v) * frame.width + u;
      if (!mask.data[i]) continue;
      ++masked;
      if (self && frame.selfMask[i]) { // the robot's own body: never part of the part
        ++robot;
        continue;
      }
      const float d = frame.depth[i];
      if (!std::isfinite(d) || d <= 0) continue;
      const Eigen::Vector3d p = backProjectPixel(frame, u, v, d);
      cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    }
  if (masked == 0) throw Error("lift", "the part mask is empty: nothing to back-project");
  if (masked < 3)
    throw Error("lift", "the part mask has only " + std::to_string(masked) + (masked == 1 ? " pixel" : " pixels") +
                            ": too little of the part was segmented to lift (is it in view and large enough?)");
  if (cloud->size() < 3)
    throw Error("lift", "the part mask covers " + std::to_string(masked) + " pixels but only " +
                            std::to_string(cloud->size()) + " have valid depth: the part lies on missing depth" +
                            (robot ? " or the robot (" + std::to_string(robot) + " pixels of its self-mask)" : ""));

  // Too few points carry no statistics: outlier removal needs a neighbourhood to compare with.
  if (params.outlierNeighbours > 0 && cloud->size() > std::size_t(4 * params.outlierNeighbours)) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(cloud);
    sor.setMeanK(params.outlierNeighbours);
    sor.setStddevMulThresh(params.outlierStddev);
    pcl::PointCloud<pcl::PointXYZ>::Ptr kept(new pcl::PointCloud<pcl::PointXYZ>);
    sor.filter(*kept);
    if (kept->size() >= 3) cloud = kept;
  }
  if (params.voxelSize > 0) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(float(params.voxelSize), float(params.voxelSize), float(params.voxelSize));
    pcl::PointCloud<pcl::PointXYZ>::Ptr sampled(new pcl::PointCloud<pcl::PointXYZ>);
    grid.filter(*sampled);
    if (sampled->size() >= 3) cloud = sampled;
  }

  PartCloud out;
  out.viewpoint = frame.T_world_cam.translation().cast<float>();
  out.points.reserve(cloud->size());
  for (const auto& p : *cloud) out.points.push_back(p.getVector3fMap());
  estimateNormals(out, params.normalNeighbours);
  return out;
}

} // namespace adarpg
