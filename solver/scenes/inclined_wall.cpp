// Scene inclined_wall: the class is in inclined_wall.hpp; this is its registry entry.
#include "solver/scenes/inclined_wall.hpp"

namespace fracsph::solver {

const Scene& inclined_wall_scene() {
  static const InclinedWall scene;
  return scene;
}

}  // namespace fracsph::solver
