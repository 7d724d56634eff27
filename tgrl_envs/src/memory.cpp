#include "tgrl_envs/memory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "random_bits.hpp"

namespace tgrl::envs {

namespace {
constexpr char kWho[] = "memory";
constexpr char kOracle[] = "memory oracle";

constexpr grid::Rgb kColours[Memory::kCellTypes] = {grid::kWallColour, grid::kFloorColour, grid::kKeyColour,
                                                    grid::kBallColour};
}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration

MemoryConfig MemoryConfig::from(ConfigReader& r) {
  MemoryConfig c;
  grid::read_common_keys(r, c);
  return c;
}

MemoryOracleConfig MemoryOracleConfig::from(ConfigReader& r) {
  MemoryOracleConfig c;
  c.success_rate = r.get_double("success_rate", c.success_rate, 0.0, 1.0);
  return c;
}

// ---------------------------------------------------------------------------------------------
// The map

const std::vector<std::string>& Memory::layout() {
  static const std::vector<std::string> rows = {
      "###########",  // 0
      "###########",  // 1
      "###########",  // 2
      "#########o#",  // 3: the top split object at (9,3)
      "#c..#####.#",  // 4: the cue at (1,4); (9,4) next to the top object
      "#.........#",  // 5
      "#...#####.#",  // 6: (9,6) next to the bottom object
      "#########o#",  // 7: the bottom split object at (9,7)
      "###########",  // 8
      "###########",  // 9
      "###########",  // 10
  };
  return rows;
}

bool Memory::is_wall(int x, int y) {
  if (x < 0 || y < 0 || x >= kSize || y >= kSize) return true;
  return layout()[y][x] == '#';
}

Memory::CellType Memory::cell_type(int x, int y) const {
  if (x == kCueX && y == kCueY) return cue_ == kKey ? kKeyCell : kBallCell;
  if (x == kSplitX && y == kTopObjectY) return top_ == kKey ? kKeyCell : kBallCell;
  if (x == kSplitX && y == kBottomObjectY) return top_ == kKey ? kBallCell : kKeyCell;
  return is_wall(x, y) ? kWall : kFloor;
}

// ---------------------------------------------------------------------------------------------
// The environment

Memory::Memory(MemoryConfig cfg) : cfg_(cfg) {
  if (!(cfg_.noise >= 0.0 && cfg_.noise <= 1.0)) throw std::invalid_argument("memory: noise must be in [0, 1]");
  if (cfg_.max_steps < 1) throw std::invalid_argument("memory: max_steps must be >= 1");
}

ObsSpec Memory::student_obs_spec() const {
  if (cfg_.obs == MemoryConfig::Obs::Vector) return {{kStudentVectorSize}};
  return {{3, kViewPixels, kViewPixels}};
}

ActionSpec Memory::action_spec() const {
  ActionSpec s;
  s.kind = ActionSpec::Kind::Discrete;
  s.n = kNumActions;
  return s;
}

Observation Memory::reset(uint64_t seed) {
  rng_.seed(seed);
  cue_ = static_cast<int>(rng_() >> 63);
  top_ = static_cast<int>(rng_() >> 63);
  pose_ = {1 + std::min(7, static_cast<int>(uniform01(rng_) * 8)), kStartY, 0};
  steps_ = 0;
  started_ = true;
  done_ = false;
  saw_cue_ = cue_in_view();
  Observation o;
  o.teacher = teacher_obs();
  o.student = student_obs();
  return o;
}

void Memory::set_pose(const grid::Pose& p) {
  if (p.dir < 0 || p.dir > 3 || cell_type(p.x, p.y) != kFloor || (p.x == kSplitX && p.y != kStartY))
    throw std::invalid_argument("memory: set_pose needs a free, non-terminal cell");
  pose_ = p;
  saw_cue_ = saw_cue_ || cue_in_view();
}

StepResult Memory::step(const Vec& action) {
  if (!started_) throw std::logic_error("memory: step() called before reset()");
  if (done_) throw std::logic_error("memory: step() called after the episode ended; call reset()");
  const int a = grid::parse_discrete_action(action, kNumActions, kWho);

  pose_ = grid::step_pose(pose_, a, [this](int x, int y) { return cell_type(x, y) != kFloor; });  // walls and objects block
  ++steps_;
  saw_cue_ = saw_cue_ || cue_in_view();

  StepResult res;
  res.reward = -2.0;
  if (pose_.x == kSplitX && (pose_.y == kTopCellY || pose_.y == kBottomCellY)) {
    res.success = pose_.y == success_y();
    res.reward = res.success ? 20.0 : -20.0;  // instead of the step cost
    res.terminated = true;
  }
  res.truncated = !res.terminated && steps_ >= cfg_.max_steps;
  done_ = res.terminated || res.truncated;
  res.obs.teacher = teacher_obs();
  res.obs.student = student_obs();
  return res;
}

bool Memory::cue_in_view() const {
  for (int row = 0; row < kView; ++row)
    for (int col = 0; col < kView; ++col) {
      int wx = 0, wy = 0;
      grid::view_to_world(pose_, kView, col, row, wx, wy);
      if (wx == kCueX && wy == kCueY) return true;
    }
  return false;
}

Vec Memory::teacher_obs() const {
  Vec v(kTeacherObsSize, 0.0f);
  v[kTeacherX + pose_.x - 1] = 1.0f;
  v[kTeacherY + pose_.y - 1] = 1.0f;
  v[kTeacherDir + pose_.dir] = 1.0f;
  v[kTeacherCue + cue_] = 1.0f;
  v[kTeacherTop + top_] = 1.0f;
  return v;
}

grid::TileImage Memory::view_image() const {
  return grid::view_picture(pose_, kView, [this](int x, int y) { return kColours[cell_type(x, y)]; });
}

Vec Memory::student_obs() {
  if (cfg_.obs == MemoryConfig::Obs::Pixels) return view_image().to_chw(cfg_.noise, rng_);
  return grid::view_one_hot(pose_, kView, kCellTypes, [this](int x, int y) { return cell_type(x, y); });
}

void Memory::render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const {
  grid::map_picture(kSize, kSize, pose_, [this](int x, int y) { return kColours[cell_type(x, y)]; })
      .to_rgb8(rgb, width, height);
}

void Memory::render_view_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const {
  view_image().to_rgb8(rgb, width, height);
}

// ---------------------------------------------------------------------------------------------
// The teacher

MemoryOracle::MemoryOracle(MemoryOracleConfig cfg) : cfg_(cfg) {
  if (!(cfg_.success_rate >= 0.0 && cfg_.success_rate <= 1.0))
    throw std::invalid_argument("memory oracle: success_rate must be in [0, 1]");
  // The map is fixed: one path table per terminal cell, the other one blocked.
  constexpr int S = Memory::kSize;
  std::vector<grid::Cell> base(static_cast<size_t>(S) * S, grid::Cell::kBlocked);
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x)
      if (!Memory::is_wall(x, y) && !(x == Memory::kCueX && y == Memory::kCueY) &&
          !(x == Memory::kSplitX && (y == Memory::kTopObjectY || y == Memory::kBottomObjectY)))
        base[y * S + x] = grid::Cell::kFree;
  std::vector<grid::Cell> top = base, bottom = base;
  top[Memory::kTopCellY * S + Memory::kSplitX] = grid::Cell::kTarget;
  top[Memory::kBottomCellY * S + Memory::kSplitX] = grid::Cell::kBlocked;
  bottom[Memory::kBottomCellY * S + Memory::kSplitX] = grid::Cell::kTarget;
  bottom[Memory::kTopCellY * S + Memory::kSplitX] = grid::Cell::kBlocked;
  to_top_ = grid::HeadingPaths(S, S, std::move(top));
  to_bottom_ = grid::HeadingPaths(S, S, std::move(bottom));
}

void MemoryOracle::reset(uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0xbb67ae8584caa73bULL);
  wrong_ = uniform01(rng) >= cfg_.success_rate;
}

ActionDist MemoryOracle::act(const Vec& obs) {
  if (obs.size() != static_cast<size_t>(Memory::kTeacherObsSize))
    throw InvalidInput(std::string(kOracle) + ": expected a 26-float observation, got " + std::to_string(obs.size()));
  for (float x : obs)
    if (!std::isfinite(x)) throw InvalidInput(std::string(kOracle) + ": observation is not finite");
  grid::Pose p;
  p.x = 1 + grid::decode_one_hot(obs, Memory::kTeacherX, 9, kOracle, "agent x one-hot");
  p.y = 1 + grid::decode_one_hot(obs, Memory::kTeacherY, 9, kOracle, "agent y one-hot");
  p.dir = grid::decode_one_hot(obs, Memory::kTeacherDir, 4, kOracle, "heading one-hot");
  const int cue = grid::decode_one_hot(obs, Memory::kTeacherCue, 2, kOracle, "cue one-hot");
  const int top = grid::decode_one_hot(obs, Memory::kTeacherTop, 2, kOracle, "top object one-hot");
  const bool terminal = p.x == Memory::kSplitX && (p.y == Memory::kTopCellY || p.y == Memory::kBottomCellY);
  if (!terminal && to_top_.cells()[p.y * Memory::kSize + p.x] != grid::Cell::kFree)
    throw InvalidInput(std::string(kOracle) + ": agent inside a wall or object");

  ActionDist out;
  out.probs.assign(Memory::kNumActions, 0.0f);
  if (terminal) {
    std::fill(out.probs.begin(), out.probs.end(), 1.0f / Memory::kNumActions);
    return out;
  }
  const bool go_top = (cue == top) != wrong_;
  out.probs[(go_top ? to_top_ : to_bottom_).best_action(p)] = 1.0f;
  return out;
}

}  // namespace tgrl::envs
