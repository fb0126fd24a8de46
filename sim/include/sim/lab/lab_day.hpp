// Lab days — what changes in the lab from one acquisition day to the next (called by apply_day,
// sim/exploration/acquisition_day.hpp): furniture moved a little (chairs more), ceiling lights
// switched on or off, the daylight's colour, strength and direction (the time of day and the
// weather), other posters and other screens. Everything is drawn from the day's seed: the same
// day seed gives the same lab. A day's `backgrounds` (the user's photos) become the posters.
//
//   SceneSpec lab = load_scene_spec(lab_scene_path());
//   apply_lab_day(lab, day);   // in place
#pragma once

#include "sim/exploration/acquisition_day.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim {

void apply_lab_day(SceneSpec& scene, const AcquisitionDay& day);

}  // namespace icub::sim
