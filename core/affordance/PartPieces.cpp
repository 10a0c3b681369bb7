#include "affordance/PartPieces.h"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

namespace adarpg {

std::vector<LabelledPart> splitIntoPieces(const LabelledPart& part, float gap, std::size_t minPoints, std::vector<int>* pieceOf) {
  const auto& pts = part.cloud.points;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(pts.size());
  for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  std::vector<pcl::PointIndices> clusters;
  if (!cloud->empty()) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(gap);
    ec.setMinClusterSize(int(std::max<std::size_t>(1, minPoints)));
    ec.setMaxClusterSize(int(pts.size()));
    ec.setSearchMethod(tree);
    ec.setInputCloud(cloud);
    ec.extract(clusters);
  }
  // Pieces in the order of their first point, so the split does not depend on PCL's order.
  for (auto& c : clusters) std::sort(c.indices.begin(), c.indices.end());
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) { return a.indices.front() < b.indices.front(); });
  if (pieceOf) pieceOf->assign(pts.size(), clusters.size() <= 1 ? 0 : -1);
  if (clusters.size() <= 1) {
    LabelledPart whole = part;
    whole.labels.clear();
    whole.partMask.clear();
    return {whole};
  }

  const Eigen::Isometry3f toBox = part.box.pose.inverse();
  const Eigen::Vector3f nLocal = part.box.pose.linear().transpose() * part.surface.normal;
  std::vector<LabelledPart> out;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    LabelledPart piece;
    piece.category = part.category;
    piece.kind = part.kind;
    piece.source = part.source + ":piece=" + std::to_string(k);
    piece.box.pose = part.box.pose;
    piece.surface = part.surface;
    piece.cloud.viewpoint = part.cloud.viewpoint;
    Eigen::AlignedBox3f extent;
    for (int i : clusters[k].indices) {
      piece.cloud.points.push_back(pts[std::size_t(i)]);
      if (i < int(part.cloud.normals.size())) piece.cloud.normals.push_back(part.cloud.normals[std::size_t(i)]);
      extent.extend(toBox * pts[std::size_t(i)]);
      if (pieceOf) (*pieceOf)[std::size_t(i)] = int(k);
    }
    // Across the surface: the piece's own extent within the link's box; along the normal:
    // the link's, so the declared face and the band around it are unchanged.
    Eigen::AlignedBox3f local = part.box.local;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(nLocal[a]) > 0.7f) continue;
      local.min()[a] = std::max(local.min()[a], extent.min()[a]);
      local.max()[a] = std::min(local.max()[a], extent.max()[a]);
      if (local.min()[a] > local.max()[a]) local.min()[a] = local.max()[a] = extent.center()[a];
    }
    piece.box.local = local;
    out.push_back(std::move(piece));
  }
  return out;
}

} // namespace adarpg
