// Scene files from arbitrary bytes: the parser either throws ConfigError or yields a scene the
// world, the ray caster, the collision check and the laser model handle without crashing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_rover.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/laser_model.h"
#include "rover_turn_assist/sim/scene.h"
#include "rover_turn_assist/sim/world.h"

using namespace rover_turn_assist;
using namespace rover_turn_assist::sim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try
  {
    // Relative heightmap paths resolve into the shipped scene folder, so real images get loaded too.
    scene = parseScene(text, "fuzz.yaml", defaultSceneDirectory());
  }
  catch (const ConfigError&)
  {
    return 0;
  }
  try
  {
    const World world(scene, rta_fuzz::roverGeometry());
    const Pose2 p = scene.start_pose;
    world.footprintCollides(p);
    world.groundContact(p);
    double incidence = 0.0;
    world.castRay({p.x_m, p.y_m, 0.3}, {1.0, 0.2, -0.1}, 5.6, incidence);
    // A full scan costs one ray per step and primitive: only for scenes of a sensible size.
    if (scene.boxes.size() + scene.cylinders.size() + scene.ramps.size() <= 64)
    {
      LaserModelConfig config;
      LaserModel laser(&world, rta_fuzz::roverGeometry(), config);
      UrgRawScan raw;
      laser.scan(
          p, [](double) { return -0.4; }, 0.0, raw);
      if (raw.size() != static_cast<std::size_t>(UrgGeometry::STEPS))
        __builtin_trap();
    }
  }
  catch (const ConfigError&)
  {
    // A heightmap image that does not exist or is not greyscale.
  }
  return 0;
}
