// Every scene, registered in one place (one file per scene beside this one).
#include "solver/scene.hpp"

namespace fracsph::solver {

const Scene& zero_gravity_droplet_scene();

const std::vector<const Scene*>& scene_registry() {
  static const std::vector<const Scene*> scenes = {&zero_gravity_droplet_scene()};
  return scenes;
}

}  // namespace fracsph::solver
