#include "models/structure/rigid_body.hpp"

namespace floatdyn {

RigidBody::RigidBody(MassProperties properties)
    : properties_(std::move(properties)), inertia_origin_(properties_.inertia_about_origin()) {}

}  // namespace floatdyn
