// An agent's pose in the world: a fixed agent's mount (where its base is, which way it faces,
// how high its shoulder is) and the world-to-agent frame conversion the backends that move an
// arm in its own base frame need. A mobile agent has no fixed pose: it is where it moves to.
#pragma once

#include <array>
#include <optional>

#include "aip/model/model.hpp"

namespace aip::translate {

/// A point or a displacement, metres: x, y, z.
using Point = std::array<double, 3>;

/// A fixed agent's mount, from the properties of roles `base`, `heading` and `shoulder-height`.
struct Pose {
  Point base{};                ///< the mount in the world's frame
  double heading = 0;          ///< radians about the vertical: the base frame's x axis from the world's
  double shoulder_height = 0;  ///< the shoulder above the mount: the centre of the reach
  [[nodiscard]] Point shoulder() const { return {base[0], base[1], base[2] + shoulder_height}; }
};

/// The agent's mount, or nullopt for an agent that gives no value for role `base` (a mobile one).
[[nodiscard]] std::optional<Pose> fixed_pose(const model::Model& m, const model::Instance& agent);

/// A point of the world's frame in the agent's base frame: the base at the origin, x along its
/// heading, z up (the vertical is shared; the mount is upright).
[[nodiscard]] Point to_agent_frame(const Pose& pose, const Point& world);

/// The distance from the agent's shoulder to a point of the world's frame.
[[nodiscard]] double distance_from_shoulder(const Pose& pose, const Point& world);

/// A position value as a point (metres), if it is one.
[[nodiscard]] std::optional<Point> point_of(const model::Value& v);

}  // namespace aip::translate
