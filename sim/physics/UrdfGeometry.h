#pragma once
/// What a URDF model's geometry means to this simulator: shapes for the camera and the
/// colliders, the uniform scale a PartNet-Mobility model needs, and mass properties for links
/// that declare none.
#include "sim/render/Visuals.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace urdf {
class Geometry;
class ModelInterface;
} // namespace urdf

namespace adarpg::sim {

/// The URDF text with every joint `<limit>` given the `effort` and `velocity` urdfdom insists
/// on, where the file leaves them out (PartNet-Mobility's do); the rest is unchanged.
std::string withCompleteJointLimits(const std::string& xml);

/// Kind and size of a URDF geometry; a mesh is read from its file, resolved against `meshDir`
/// (the URDF's folder). Nothing for an empty geometry. Throws naming `field`.
std::optional<VisualShape> shapeOf(const std::shared_ptr<urdf::Geometry>& g, const std::string& meshDir,
                                   const std::string& field);

/// Scales every length of the model by `s`: geometry, origins, prismatic limits; masses by s^3
/// and inertias by s^5 (the same material).
void scaleModel(urdf::ModelInterface& model, double s);

/// Mass properties of a solid box of `mass` filling `box`: its centre, and principal inertias
/// with a floor that keeps small links stable in the solver.
void boxInertia(const Eigen::AlignedBox3d& box, double mass, Eigen::Vector3d& com, Eigen::Vector3d& inertia);

/// Gives every link without an `<inertial>` one: mass `massOf(link, volume)`, where volume is
/// that of its collision shapes (m^3: the primitives, meshes' convex hulls; of its visuals when
/// it has no collision), and the inertia of those shapes' bounding box.
void fillMissingInertia(urdf::ModelInterface& model, const std::string& meshDir,
                        const std::function<double(const std::string&, double)>& massOf);

} // namespace adarpg::sim
