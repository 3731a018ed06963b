// The frames of a drawing, and the main job's frames drawn while its plan is verified.
#include "api/frames.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>

#include "api/render.h"
#include "common/error.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "oracle/plan_records.h"
#include "render/framing.h"
#include "render/png_pool.h"
#include "render/renderer.h"

namespace qtree::api {

namespace fs = std::filesystem;

Scratch::Scratch(const std::string& out_dir) : out_(out_dir) {
  const fs::path parent = out_.has_parent_path() ? out_.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw InputError({InputProblem{out_dir, 0, 0, "the output folder's parent does not exist"}});
  }
  dir_ = parent / (".qtree-render-" + std::to_string(::getpid()));
  fs::remove_all(dir_, ec);
  if (!fs::create_directories(dir_, ec) || ec) {
    throw InputError({InputProblem{out_dir, 0, 0, "cannot write in the output folder"}});
  }
}

Scratch::~Scratch() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::string Scratch::Frame(size_t index) const { return File(Format("frame_%05zu.png", index)); }

void Scratch::RemoveFrames() const {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    if (entry.path().filename().string().rfind("frame_", 0) == 0) fs::remove(entry.path(), ec);
  }
}

void Scratch::MoveIntoPlace() const {
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (ec) throw InputError({InputProblem{out_.string(), 0, 0, "cannot create the output folder"}});
  for (const auto& entry : fs::directory_iterator(out_)) {
    if (entry.path().filename().string().rfind("frame_", 0) == 0) fs::remove(entry.path(), ec);
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    fs::rename(entry.path(), out_ / entry.path().filename(), ec);
    if (ec) throw InputError({InputProblem{out_.string(), 0, 0, "cannot write in the output folder"}});
  }
}

scene::SceneSpec DrawingScene(scene::SceneSpec s, int width, int height) {
  s.render_width = std::max({s.render_width, width, kOverviewSize});
  s.render_height = std::max({s.render_height, height, kOverviewSize});
  return s;
}

FramePlan::FramePlan(const scene::SceneSpec& s, const taskplan::Sequence& plan,
                     std::vector<motion::MotionRecord> recorded, const std::string& camera_name, int width, int height,
                     sim::World& w)
    : scene(&s), sequence(plan), moves(std::move(recorded)), camera(camera_name) {
  before = oracle::StatesBefore(w, moves);
  // a camera named stays where it is; else the view follows each move
  if (camera.empty()) {
    framing = std::make_unique<render::Framing>(render::FrameMoves(
        s, w, moves, sequence, width, height, [&](size_t k, const motion::RecordedFrame* f) { Pose(w, {k, f}); }));
  }
}

FramePlan::~FramePlan() = default;

std::vector<FramePlan::Job> FramePlan::Jobs() const {
  std::vector<Job> jobs = {{0, nullptr}};
  for (size_t k = 0; k < moves.size(); ++k) {
    for (const motion::RecordedFrame& f : moves[k].frames) jobs.push_back({k, &f});
  }
  if (moves.size() == sequence.size()) jobs.push_back({moves.size(), nullptr});
  return jobs;
}

void FramePlan::Pose(sim::World& w, const Job& job) const {
  std::vector<int> all(before[job.step].size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  w.SetPositions(all, before[job.step]);
  if (job.frame != nullptr) w.SetPositions(moves[job.step].qpos_index, job.frame->values);
}

render::Decorations Highlights(const scene::SceneSpec& s, const std::string& moving) {
  render::Decorations d;
  if (!moving.empty() && moving != s.target.name) d.highlights.push_back({moving, {1.0f, 0.55f, 0.1f, 1}, 0.35f, moving});
  d.highlights.push_back({s.target.name, {0.2f, 0.85f, 0.3f, 1}, 0.3f, s.target.name});
  return d;
}

struct FrameDrawer::Impl {
  Impl(const sim::World& w, const RenderOptions& args)
      : encoders(std::max(1, args.threads - 1), 8, 1), renderer(w, args.width, args.height, true) {
    // shadows cost half a frame, the floor's reflection draws the scene again: the keyframes
    // have both
    renderer.set_shadows(false);
    renderer.set_reflections(false);
  }
  // the drawn frames wait for an encoder (a few at most: memory stays bounded)
  render::PngPool encoders;
  render::OffscreenRenderer renderer;
};

FrameDrawer::FrameDrawer(const sim::World& w, const RenderOptions& args) : impl_(std::make_unique<Impl>(w, args)) {}

FrameDrawer::~FrameDrawer() = default;

bool FrameDrawer::Draw(const FramePlan& plan, const std::vector<FramePlan::Job>& jobs, size_t from, size_t to,
                       sim::World& w, const Scratch& scratch, const std::atomic<bool>* cancel) {
  const scene::SceneSpec& s = *plan.scene;
  // the view the first move eases in from: the scene's at the start
  render::FreeView start;
  if (plan.framing) {
    plan.Pose(w, jobs.front());
    start = plan.framing->OfScene(w);
  }
  for (size_t i = from; i < to; ++i) {
    ThrowIfInterrupted();
    if (cancel != nullptr && cancel->load()) return false;
    const FramePlan::Job& job = jobs[i];
    plan.Pose(w, job);
    const size_t k = job.step;
    const std::string moving = k < plan.sequence.size() ? plan.sequence[k] : "";
    render::Decorations d = Highlights(s, moving);
    d.caption = RenderCaption(k, plan.sequence.size(), moving,
                              job.frame != nullptr ? motion::PhaseName(job.frame->phase) : "start");
    render::Image image;
    if (!plan.framing) {
      image = impl_->renderer.Render(w, plan.camera, d);
    } else if (job.frame == nullptr) {
      image = impl_->renderer.Render(w, i == 0 ? start : plan.framing->OfScene(w), d);
    } else {
      const std::vector<motion::RecordedFrame>& fr = plan.moves[k].frames;
      const size_t index = static_cast<size_t>(job.frame - fr.data());
      image = impl_->renderer.Render(w, plan.framing->OfMoveFrame(k, index, fr.size(), start), d);
    }
    if (!impl_->encoders.Write(std::move(image), scratch.Frame(i))) return false;
  }
  return true;
}

void FrameDrawer::Finish() { impl_->encoders.Finish(); }

FramesAhead::FramesAhead(const scene::SceneSpec& s, const RenderOptions& args, const std::string& out_dir)
    : scene_(DrawingScene(s, args.width, args.height)), args_(args), scratch_(out_dir), world_(scene_),
      initial_(world_.Save()) {
  render::StartDriver();  // its threads at the caller's priority, not at the drawing thread's
  thread_ = std::thread([this] { Work(); });
}

FramesAhead::~FramesAhead() {
  cancel_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FramesAhead::Offer(const taskplan::Sequence& candidate, std::vector<motion::MotionRecord> recorded) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    if (candidate != candidate_) {
      restart_ = drawn_jobs_ > 0 || !offered_.empty();
      candidate_ = candidate;
    }
    offered_ = std::move(recorded);
  }
  changed_.notify_all();
}

size_t FramesAhead::Complete(const taskplan::Sequence& plan) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // frames of another plan are not waited for
    if (plan != candidate_) cancel_ = true;
    done_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (failed_) std::rethrow_exception(failed_);
  if (plan != candidate_ || cancel_) {
    scratch_.RemoveFrames();
    return 0;
  }
  return drawn_jobs_;
}

void FramesAhead::Work() {
  // this thread (and the encoders it starts) yields to the verification it runs beside
  setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
  try {
    auto drawer = std::make_unique<FrameDrawer>(world_, args_);
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return done_ || restart_ || offered_.size() > drawn_moves_; });
      if (cancel_) break;
      if (restart_) {
        // the frames of the candidate before go: its encoders first
        lock.unlock();
        drawer.reset();
        scratch_.RemoveFrames();
        drawer = std::make_unique<FrameDrawer>(world_, args_);
        lock.lock();
        restart_ = false;
        drawn_moves_ = drawn_jobs_ = 0;
        continue;
      }
      if (offered_.size() <= drawn_moves_) break;  // done, every move offered drawn
      // the next move, with the moves before it (their views ease into its)
      const size_t k = drawn_moves_, from = drawn_jobs_;
      const taskplan::Sequence sequence = candidate_;
      std::vector<motion::MotionRecord> moves(offered_.begin(), offered_.begin() + static_cast<long>(k) + 1);
      lock.unlock();
      world_.Restore(initial_);
      const FramePlan plan(scene_, sequence, std::move(moves), args_.camera, args_.width, args_.height, world_);
      const std::vector<FramePlan::Job> jobs = plan.Jobs();
      const bool drawn = drawer->Draw(plan, jobs, from, jobs.size(), world_, scratch_, &cancel_);
      lock.lock();
      if (!drawn) break;
      if (!restart_) {
        drawn_moves_ = k + 1;
        drawn_jobs_ = jobs.size();
      }
    }
    lock.unlock();
    drawer->Finish();
  } catch (...) {
    failed_ = std::current_exception();
  }
}

}  // namespace qtree::api
