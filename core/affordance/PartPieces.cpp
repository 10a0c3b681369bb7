#include "core/affordance/PartPieces.h"
#include "core/affordance/Annotation.h"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

namespace adarpg {
namespace {

Eigen::Vector3f centroidOf(const std::vector<Eigen::Vector3f>& pts, const pcl::PointIndices& c) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int i : c.indices) sum += pts[std::size_t(i)];
  return sum / float(c.indices.size());
}

/// A piece is a part of its own only where it holds some of the affordance surface (a point
/// within the annotation band of the plane): the cluster behind a knob whose thin spindle the
/// camera does not see (its back plate) is the same part, seen in two, and joins the nearest
/// piece that does. With no cluster on the surface the clusters stay as they are.
std::vector<pcl::PointIndices> joinOffSurfaceClusters(const LabelledPart& part,
                                                      std::vector<pcl::PointIndices> clusters) {
  if (clusters.size() <= 1) return clusters;
  const auto& pts = part.cloud.points;
  const float band = surfaceBand(part);
  std::vector<pcl::PointIndices> on, off;
  for (auto& c : clusters) {
    const bool reaches = std::any_of(c.indices.begin(), c.indices.end(), [&](int i) {
      return std::abs(part.surface.distance(pts[std::size_t(i)])) <= band;
    });
    (reaches ? on : off).push_back(std::move(c));
  }
  if (on.empty()) return off;
  for (const auto& c : off) {
    const Eigen::Vector3f m = centroidOf(pts, c);
    std::size_t best = 0;
    float bestDistance = (centroidOf(pts, on[0]) - m).norm();
    for (std::size_t k = 1; k < on.size(); ++k) {
      const float d = (centroidOf(pts, on[k]) - m).norm();
      if (d < bestDistance) {
        best = k;
        bestDistance = d;
      }
    }
    on[best].indices.insert(on[best].indices.end(), c.indices.begin(), c.indices.end());
    std::sort(on[best].indices.begin(), on[best].indices.end());
  }
  std::sort(on.begin(), on.end(), [](const auto& a, const auto& b) { return a.indices.front() < b.indices.front(); });
  return on;
}

} // namespace

std::vector<LabelledPart> splitIntoPieces(const LabelledPart& part, float gap, std::size_t minPoints,
                                          std::vector<int>* pieceOf) {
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
  std::sort(clusters.begin(), clusters.end(),
            [](const auto& a, const auto& b) { return a.indices.front() < b.indices.front(); });
  clusters = joinOffSurfaceClusters(part, std::move(clusters));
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
