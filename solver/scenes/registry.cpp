// Every scene, registered in one place (one file per scene beside this one).
#include "solver/scene.hpp"

namespace fracsph::solver {

const Scene& zero_gravity_droplet_scene();
const Scene& test_fast_scene();   // for tests only
const Scene& test_fault_scene();  // for tests only
const Scene& sessile_droplet_scene();
const Scene& inclined_wall_scene();
const Scene& poiseuille_channel_scene();
const Scene& nusselt_film_scene();
const Scene& shear_wave_scene();
const Scene& couette_flow_scene();
const Scene& fracture_scene();
const Scene& liquid_slab_scene();

const std::vector<const Scene*>& scene_registry() {
  static const std::vector<const Scene*> scenes = {
      &zero_gravity_droplet_scene(), &test_fast_scene(),          &test_fault_scene(),   &sessile_droplet_scene(),
      &inclined_wall_scene(),        &poiseuille_channel_scene(), &nusselt_film_scene(), &shear_wave_scene(),
      &couette_flow_scene(),         &fracture_scene(),           &liquid_slab_scene()};
  return scenes;
}

}  // namespace fracsph::solver
