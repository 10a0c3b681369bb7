#pragma once
/// Geometric part proposals from one RGB-D frame: the table plane removed, the object
/// isolated, and the object split into candidate part regions at depth discontinuities,
/// surface creases and colour edges. Reads only rgb, depth, K and the camera pose, never
/// the simulator's link ids.
#include "core/geometry/Camera.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace adarpg {

/// What the lexicon scores: one candidate part region and its measured attributes.
struct PartRegion {
  int id = 0;
  std::size_t pixels = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;    ///< pixel box, [x0, x1) x [y0, y1)
  Eigen::Vector3f meanRgb{0, 0, 0};      ///< 0..1
  Eigen::Vector3f centroid{0, 0, 0};     ///< world frame, metres
  float zMin = 0, zMax = 0, zMedian = 0; ///< world heights (table top is z = 0)
  float zTop = 0;                        ///< 95th percentile height: the top, without stray edge pixels
  float zLow = 0;                        ///< 1st percentile height: the bottom, without stray edge pixels
  float extent = 0;                      ///< longest principal extent, metres
  float elongation = 1;                  ///< longest / second principal extent (>= 1)
  float verticality = 0;                 ///< |z| of the longest principal axis, 0..1
  float flatness = 1; ///< spread across its thinnest principal axis over the middle one's: 0 for a plane, 1 for a ball
  Eigen::Vector3f normal{0, 0, 1}; ///< its thinnest principal axis, world frame (a flat region's normal)
  float radial = 0;                ///< horizontal distance of the centroid from the object's axis, metres
  float standoff = 0;              ///< how far it stands in front of the surface around it (toward the camera), metres
  int host = -1;                   ///< the region whose surface that is (-1: none measured)
  /// The pieces that stand out of the host's surface with it and touch it (a lever, its
  /// stem and its base plate): itself first. Only itself when it stands on nothing.
  std::vector<int> assembly;
};

/// The object and its candidate parts in one frame.
struct PartRegionMap {
  int width = 0, height = 0;
  std::vector<std::int32_t> label;      ///< region index per pixel, -1 off the object
  std::vector<PartRegion> regions;      ///< index = label
  float objectZMax = 0;                 ///< top of the object, world z
  float objectRadius = 0;               ///< horizontal radius of the object around its axis
  int bodyRegion = -1;                  ///< the largest region (the object's body)
  Eigen::Vector3f cameraRight{0, 1, 0}; ///< world direction of the image's +u (left to right)
  bool empty() const { return regions.empty(); }
};

/// Tunables of the proposal stage (defaults were measured on the simulated tasks).
struct PartRegionParams {
  float tableClearance = 0.004f;    ///< metres above z = 0 that count as the object
  float creaseDeg = 35.f;           ///< normal change between neighbours that splits facets
  float colourAngleDeg = 3.5f;      ///< chromaticity change between neighbours that splits facets
  float brightnessStep = 1.18f;     ///< brightness ratio between neighbours that splits facets
  float mergeAngleDeg = 5.0f;       ///< facets of one colour are merged below this colour angle...
  float mergeBrightness = 1.9f;     ///< ... and this brightness ratio
  int minRegionPixels = 25;         ///< smaller facets join their longest-bordering neighbour
  float convexity = 0.12f;          ///< |(n_a - n_e) . d| below this is a smooth border, above it convex or concave
  float concaveShare = 0.2f;        ///< faces with more concave border pairs than this share are separate parts
  float faceChromaDeg = 3.0f;       ///< faces of one part differ in chromaticity by less than this...
  float faceJumpShare = 0.5f;       ///< ... and have fewer depth jumps than this share of their border
  float attachedChromaDeg = 2.0f;   ///< ... and pieces of one part meeting at a concave seam by less than this
  float attachedSaturation = 0.25f; ///< ... when both are coloured at least this much (greys have no hue)
  float greyPieceRatio = 3.0f;      ///< ... or, grey, the larger has at most this many times the pixels
  float attachedOutline = 0.5f;     ///< ... and their border is this share of a square's outline of the smaller
  float stepMetres = 0.0008f;       ///< a step between parallel surfaces at least this high (and a pixel's width)...
  float stepParallelDeg = 20.f;     ///< ... whose normals differ by less than this...
  float raisedShare = 0.5f; ///< ... along more than this share of a border: the smaller side is raised out of the other
};

/// Splits the frame's object into part regions. Throws adarpg::Error("ground", ...) when
/// the frame lacks depth or intrinsics. Returns an empty map when nothing stands on the table.
PartRegionMap proposePartRegions(const Frame& frame, const PartRegionParams& params = {});

} // namespace adarpg
