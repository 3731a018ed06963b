// The frames of a drawing: the scratch folder they go to, how one is posed and drawn, and the
// frames the main job draws while the plan is still being verified in physics (not installed).
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "api/options.h"
#include "motion/relocation.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/scene_spec.h"
#include "sim/world.h"
#include "taskplan/oracle.h"

namespace qtree::render {
struct Framing;
}  // namespace qtree::render

namespace qtree::api {

// A scratch folder beside the output folder: everything is written there first and moved into
// place only when all of it succeeded; removed in any case.
class Scratch {
 public:
  explicit Scratch(const std::string& out_dir);
  ~Scratch();
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::string File(const std::string& name) const { return (dir_ / name).string(); }
  std::string Frame(size_t index) const;  // frame_%05zu.png
  void RemoveFrames() const;              // every frame written so far
  // Old frames out of the output folder, the new files in.
  void MoveIntoPlace() const;

 private:
  std::filesystem::path out_, dir_;
};

// The overview's side (pixels).
constexpr int kOverviewSize = 720;

// The scene a drawing compiles: its off-screen buffer large enough for `width` x `height` and
// the overview.
scene::SceneSpec DrawingScene(scene::SceneSpec s, int width, int height);

// A plan's frames in order: the scene before the plan, every recorded frame of every move,
// the scene after it. `moves` may be a prefix of the plan's (the frames drawn ahead).
struct FramePlan {
  // One frame to draw: the step it belongs to (moves.size() for none) and its recorded state.
  struct Job {
    size_t step = 0;
    const motion::RecordedFrame* frame = nullptr;  // nullptr: the state before `step`
  };

  const scene::SceneSpec* scene = nullptr;
  taskplan::Sequence sequence;                 // the whole plan (the captions count its steps)
  std::vector<motion::MotionRecord> moves;      // the moves recorded so far, in order
  std::vector<std::vector<float>> before;       // the joint coordinates before each move and after the last
  std::string camera;                           // a named camera, or "" (the view follows each move)
  std::unique_ptr<render::Framing> framing;     // camera "": the views of the moves

  // `w` in the scene's state before the plan; left posed.
  FramePlan(const scene::SceneSpec& s, const taskplan::Sequence& plan, std::vector<motion::MotionRecord> recorded,
            const std::string& camera_name, int width, int height, sim::World& w);
  ~FramePlan();
  FramePlan(const FramePlan&) = delete;
  FramePlan& operator=(const FramePlan&) = delete;

  // Every frame: the start, the moves' frames; the end only when every move is recorded.
  std::vector<Job> Jobs() const;
  // Puts `w` in a job's state.
  void Pose(sim::World& w, const Job& job) const;
};

// The moved object in orange, labelled; the target in green, labelled.
render::Decorations Highlights(const scene::SceneSpec& s, const std::string& moving);

// Draws frames on one OSMesa context (llvmpipe spreads each frame over the cores itself; two
// contexts drawing at once crash Mesa's OSMesa) while `threads` - 1 others encode them (at
// least one). Made on the thread that draws.
class FrameDrawer {
 public:
  FrameDrawer(const sim::World& w, const RenderOptions& args);
  ~FrameDrawer();
  FrameDrawer(const FrameDrawer&) = delete;
  FrameDrawer& operator=(const FrameDrawer&) = delete;

  // Draws jobs [from, to) of `plan` (numbered by their place) into `scratch`, posing `w`;
  // false when an encoder failed (Finish says why) or `cancel` was set.
  bool Draw(const FramePlan& plan, const std::vector<FramePlan::Job>& jobs, size_t from, size_t to, sim::World& w,
            const Scratch& scratch, const std::atomic<bool>* cancel = nullptr);
  // Waits until every frame is written; throws the first encoder's error.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The main job's frames drawn ahead: while the lazy proof verifies its candidate plan in
// physics move by move, a thread draws each verified move's frames into the drawing's scratch
// folder; a candidate that changes starts the frames again. Draws nothing into the output
// folder itself (the drawing of the plan moves the frames there).
class FramesAhead {
 public:
  FramesAhead(const scene::SceneSpec& s, const RenderOptions& args, const std::string& out_dir);
  ~FramesAhead();  // stops the thread
  FramesAhead(const FramesAhead&) = delete;
  FramesAhead& operator=(const FramesAhead&) = delete;

  // The candidate plan `candidate`, its moves `recorded` (a prefix, in order) verified.
  void Offer(const taskplan::Sequence& candidate, std::vector<motion::MotionRecord> recorded);
  // Waits for the frames of the moves offered and stops the thread; returns how many of the
  // plan's jobs are drawn (the frames before them are in scratch()), 0 when the plan is not the
  // candidate drawn. Throws what the thread met.
  size_t Complete(const taskplan::Sequence& plan);

  const Scratch& scratch() const { return scratch_; }
  const scene::SceneSpec& scene() const { return scene_; }

 private:
  void Work();

  scene::SceneSpec scene_;
  RenderOptions args_;
  Scratch scratch_;
  sim::World world_;                       // posed by the thread only
  const sim::Snapshot initial_;            // its state before the plan
  std::mutex mutex_;
  std::condition_variable changed_;
  taskplan::Sequence candidate_;           // guarded by mutex_
  std::vector<motion::MotionRecord> offered_;
  bool restart_ = false, done_ = false;
  std::atomic<bool> cancel_{false};        // the destructor's: stop at the next frame
  size_t drawn_moves_ = 0, drawn_jobs_ = 0;
  std::exception_ptr failed_;
  std::thread thread_;
};

}  // namespace qtree::api
