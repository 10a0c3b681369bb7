#pragma once
/// Bullet collision shapes of the visual shapes a URDF model's links are made of. Internal to
/// sim/physics (it includes Bullet).
#include "sim/render/Visuals.h"

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <memory>

namespace adarpg::sim {

/// Collision margin of every object shape (World::addUrdf sets it on each).
constexpr btScalar kShapeMargin = btScalar(0.001);

/// The Bullet shape of a primitive, centred on its own frame: a box, a 32-sided prism for a
/// cylinder, a sphere, or a mesh's convex hull (a box when the mesh is one).
std::unique_ptr<btCollisionShape> collisionShapeOf(const VisualShape& p);

/// The Bullet shape of a primitive on a link that never moves (fixed to the world through fixed
/// joints only): a mesh that is not a box (wherever the box stands in the mesh's frame)
/// collides as its own triangles, concave as it is. The
/// hull of a cabinet's carcass or a door's frame fills the openings its drawers and doors sit
/// in, and the fingers closing on a drawer's front then held the carcass. The triangle tree is
/// built once per mesh and shared by every scale. Other primitives as collisionShapeOf.
std::unique_ptr<btCollisionShape> stillCollisionShapeOf(const VisualShape& p);

/// Volume (m^3) of what the shape collides as: the primitive, or the mesh's convex hull. A
/// mesh's hull is computed once per mesh and scale and shared with collisionShapeOf.
double collisionVolume(const VisualShape& p);

} // namespace adarpg::sim
