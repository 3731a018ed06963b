// Where the frames of a plan are seen from: a free camera along the scene's viewing direction,
// framed per relocation on the arm and the object it moves, and on every object for the scene's
// own pictures (the start, the keyframes, the end).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motion/relocation.h"
#include "render/camera.h"
#include "scene/scene_spec.h"
#include "sim/world.h"

namespace qtree::render {

// The views of one plan's drawing.
struct Framing {
  double azimuth = 0, elevation = 0;   // the scene's first camera's direction, or the default's
  double fovy = 45, aspect = 4.0 / 3;
  std::vector<FreeView> moves; // one per relocation: the arm and the moved object inside

  // The view that holds the arm and every object in the world's current state.
  FreeView OfScene(const sim::World& w) const;
  // The view of frame `index` of move k (of `count`): eased in from the previous move's view
  // (or `start` for the first) over the move's first frames.
  FreeView OfMoveFrame(size_t k, size_t index, size_t count, const FreeView& start) const;
};

// Frames a plan's moves; `w` is posed by `pose(k, frame)` (frame null: the state before move k)
// and left in an unspecified state.
Framing FrameMoves(const scene::SceneSpec& s, sim::World& w, const std::vector<motion::MotionRecord>& moves,
                   const std::vector<std::string>& sequence, int width, int height,
                   const std::function<void(size_t, const motion::RecordedFrame*)>& pose);

}  // namespace qtree::render
