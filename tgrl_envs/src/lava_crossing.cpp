#include "tgrl_envs/lava_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "random_bits.hpp"

namespace tgrl::envs {

namespace {
constexpr char kWho[] = "lava_crossing";
constexpr char kOracle[] = "lava_crossing oracle";

constexpr grid::Rgb kColours[LavaCrossing::kCellTypes] = {grid::kWallColour, grid::kLavaColour, grid::kGoalColour,
                                                          grid::kFloorColour};

// splitmix64's finaliser: a well-mixed 64-bit hash of a 64-bit value.
uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform integer in [0, n), n >= 1, from raw generator bits.
int uniform_int(std::mt19937_64& rng, int n) {
  return std::min(n - 1, static_cast<int>(uniform01(rng) * n));
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration

LavaCrossingConfig LavaCrossingConfig::from(ConfigReader& r) {
  LavaCrossingConfig c;
  grid::read_common_keys(r, c);
  c.rivers = static_cast<int>(r.get_int("rivers", c.rivers, 0, LavaCrossing::kMaxRivers));
  return c;
}

LavaCrossingOracleConfig LavaCrossingOracleConfig::from(ConfigReader& r) {
  LavaCrossingOracleConfig c;
  c.success_rate = r.get_double("success_rate", c.success_rate, 0.0, 1.0);
  c.slip = r.get_double("slip", c.slip, 0.0, 0.99);
  c.mistakes = r.get_double("mistakes", c.mistakes, 0.0, 0.99);
  return c;
}

// ---------------------------------------------------------------------------------------------
// The environment

LavaCrossing::LavaCrossing(LavaCrossingConfig cfg) : cfg_(cfg) {
  if (!(cfg_.noise >= 0.0 && cfg_.noise <= 1.0)) throw std::invalid_argument("lava_crossing: noise must be in [0, 1]");
  if (cfg_.max_steps < 1) throw std::invalid_argument("lava_crossing: max_steps must be >= 1");
  if (cfg_.rivers < 0 || cfg_.rivers > kMaxRivers)
    throw std::invalid_argument("lava_crossing: rivers must be in [0, 12]");
}

ObsSpec LavaCrossing::student_obs_spec() const {
  if (cfg_.obs == LavaCrossingConfig::Obs::Vector) return {{kStudentVectorSize}};
  return {{3, kViewPixels, kViewPixels}};
}

ActionSpec LavaCrossing::action_spec() const {
  ActionSpec s;
  s.kind = ActionSpec::Kind::Discrete;
  s.n = kNumActions;
  return s;
}

bool LavaCrossing::is_wall(int x, int y) { return x <= 0 || y <= 0 || x >= kSize - 1 || y >= kSize - 1; }

bool LavaCrossing::is_lava(int x, int y) const { return !is_wall(x, y) && lava_[y * kSize + x] != 0; }

LavaCrossing::CellType LavaCrossing::cell_type(int x, int y) const {
  if (is_wall(x, y)) return kWall;
  if (is_lava(x, y)) return kLava;
  if (x == kGoalX && y == kGoalY) return kGoal;
  return kFloor;
}

void LavaCrossing::draw_rivers() {
  lava_.fill(0);
  rivers_.clear();
  // The 12 candidates; the first `rivers` of a partial Fisher-Yates shuffle are used.
  std::array<River, kMaxRivers> cand;
  for (int k = 0; k < kMaxRivers / 2; ++k) {
    cand[k] = {true, 2 + 2 * k, 0};
    cand[kMaxRivers / 2 + k] = {false, 2 + 2 * k, 0};
  }
  for (int i = 0; i < cfg_.rivers; ++i) std::swap(cand[i], cand[i + uniform_int(rng_, kMaxRivers - i)]);
  std::vector<int> cols, rows;  // vertical rivers' x, horizontal rivers' y
  for (int i = 0; i < cfg_.rivers; ++i) (cand[i].vertical ? cols : rows).push_back(cand[i].pos);
  std::sort(cols.begin(), cols.end());
  std::sort(rows.begin(), rows.end());
  for (int x : cols)
    for (int y = 1; y <= kInterior; ++y) lava_[y * kSize + x] = 1;
  for (int y : rows)
    for (int x = 1; x <= kInterior; ++x) lava_[y * kSize + x] = 1;

  // A monotone route through the rooms: one east move per column river, one south move per row
  // river, in random order (Fisher-Yates); each river opens where the route crosses it.
  std::vector<bool> east(cols.size() + rows.size(), false);
  std::fill(east.begin(), east.begin() + static_cast<long>(cols.size()), true);
  for (int i = static_cast<int>(east.size()) - 1; i > 0; --i) {
    const int j = uniform_int(rng_, i + 1);
    const bool t = east[i];
    east[i] = east[j];
    east[j] = t;
  }
  std::vector<int> bx{0}, by{0};  // room bounds: walls and rivers
  bx.insert(bx.end(), cols.begin(), cols.end());
  bx.push_back(kSize - 1);
  by.insert(by.end(), rows.begin(), rows.end());
  by.push_back(kSize - 1);
  std::vector<int> col_gap(cols.size()), row_gap(rows.size());
  size_t room_x = 0, room_y = 0;
  for (bool e : east) {
    if (e) {  // cross column river room_x, at a row strictly inside the current room row
      const int y = by[room_y] + 1 + uniform_int(rng_, by[room_y + 1] - by[room_y] - 1);
      col_gap[room_x] = y;
      lava_[y * kSize + cols[room_x]] = 0;
      ++room_x;
    } else {
      const int x = bx[room_x] + 1 + uniform_int(rng_, bx[room_x + 1] - bx[room_x] - 1);
      row_gap[room_y] = x;
      lava_[rows[room_y] * kSize + x] = 0;
      ++room_y;
    }
  }
  for (size_t i = 0; i < cols.size(); ++i) rivers_.push_back({true, cols[i], col_gap[i]});
  for (size_t i = 0; i < rows.size(); ++i) rivers_.push_back({false, rows[i], row_gap[i]});
}

Observation LavaCrossing::reset(uint64_t seed) {
  rng_.seed(seed);
  draw_rivers();
  pose_ = kStart;
  steps_ = 0;
  started_ = true;
  done_ = false;
  in_lava_ = false;
  Observation o;
  o.teacher = teacher_obs();
  o.student = student_obs();
  return o;
}

StepResult LavaCrossing::step(const Vec& action) {
  if (!started_) throw std::logic_error("lava_crossing: step() called before reset()");
  if (done_) throw std::logic_error("lava_crossing: step() called after the episode ended; call reset()");
  const int a = grid::parse_discrete_action(action, kNumActions, kWho);  // throws before any change

  pose_ = grid::step_pose(pose_, a, is_wall);  // into a wall: stays
  ++steps_;

  StepResult res;
  res.reward = -2.0;  // every step costs, the terminal one included (as in Tiger Door)
  if (is_lava(pose_.x, pose_.y)) {
    in_lava_ = true;
    res.reward -= 100.0;
    res.terminated = true;
  } else if (pose_.x == kGoalX && pose_.y == kGoalY) {
    res.reward += 100.0;
    res.terminated = true;
    res.success = true;
  }
  res.truncated = !res.terminated && steps_ >= cfg_.max_steps;
  done_ = res.terminated || res.truncated;
  res.obs.teacher = teacher_obs();
  res.obs.student = student_obs();
  return res;
}

Vec LavaCrossing::teacher_obs() const {
  Vec v(kTeacherObsSize, 0.0f);
  v[kTeacherX + pose_.x - 1] = 1.0f;
  v[kTeacherY + pose_.y - 1] = 1.0f;
  v[kTeacherDir + pose_.dir] = 1.0f;
  for (int y = 1; y <= kInterior; ++y)
    for (int x = 1; x <= kInterior; ++x)
      if (is_lava(x, y)) v[kTeacherLava + (y - 1) * kInterior + (x - 1)] = 1.0f;
  return v;
}

grid::TileImage LavaCrossing::view_image() const {
  return grid::view_picture(pose_, kView, [this](int x, int y) { return kColours[cell_type(x, y)]; });
}

Vec LavaCrossing::student_obs() {
  if (cfg_.obs == LavaCrossingConfig::Obs::Pixels) return view_image().to_chw(cfg_.noise, rng_);
  return grid::view_one_hot(pose_, kView, kCellTypes, [this](int x, int y) { return cell_type(x, y); });
}

void LavaCrossing::render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const {
  grid::map_picture(kSize, kSize, pose_, [this](int x, int y) { return kColours[cell_type(x, y)]; })
      .to_rgb8(rgb, width, height);
}

void LavaCrossing::render_view_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const {
  view_image().to_rgb8(rgb, width, height);
}

// ---------------------------------------------------------------------------------------------
// The teacher

LavaCrossingOracle::LavaCrossingOracle(LavaCrossingOracleConfig cfg) : cfg_(cfg) {
  if (!(cfg_.success_rate >= 0.0 && cfg_.success_rate <= 1.0))
    throw std::invalid_argument("lava_crossing oracle: success_rate must be in [0, 1]");
  if (!(cfg_.slip >= 0.0 && cfg_.slip < 1.0))
    throw std::invalid_argument("lava_crossing oracle: slip must be in [0, 1)");
  if (!(cfg_.mistakes >= 0.0 && cfg_.mistakes < 1.0))
    throw std::invalid_argument("lava_crossing oracle: mistakes must be in [0, 1)");
}

void LavaCrossingOracle::reset(uint64_t seed) {
  // A stream of its own: the env's seed unchanged would replay the env's draws.
  std::mt19937_64 rng(seed ^ 0x6a09e667f3bcc909ULL);
  to_lava_ = uniform01(rng) >= cfg_.success_rate;  // never with p = 1, always with p = 0
}

ActionDist LavaCrossingOracle::act(const Vec& obs) {
  constexpr int S = LavaCrossing::kSize, N = LavaCrossing::kInterior;
  if (obs.size() != static_cast<size_t>(LavaCrossing::kTeacherObsSize))
    throw InvalidInput(std::string(kOracle) + ": expected a " + std::to_string(LavaCrossing::kTeacherObsSize) +
                       "-float observation, got " + std::to_string(obs.size()));
  for (float x : obs)
    if (!std::isfinite(x)) throw InvalidInput(std::string(kOracle) + ": observation is not finite");
  grid::Pose p;
  p.x = 1 + grid::decode_one_hot(obs, LavaCrossing::kTeacherX, N, kOracle, "agent x one-hot");
  p.y = 1 + grid::decode_one_hot(obs, LavaCrossing::kTeacherY, N, kOracle, "agent y one-hot");
  p.dir = grid::decode_one_hot(obs, LavaCrossing::kTeacherDir, 4, kOracle, "heading one-hot");
  std::vector<uint8_t> map(static_cast<size_t>(N) * N);
  for (size_t i = 0; i < map.size(); ++i) {
    const float f = obs[LavaCrossing::kTeacherLava + i];
    if (f != 0.0f && f != 1.0f) throw InvalidInput(std::string(kOracle) + ": lava flags must be 0 or 1");
    map[i] = f == 1.0f;
  }
  if (map[(N - 1) * N + (N - 1)]) throw InvalidInput(std::string(kOracle) + ": lava on the goal cell");

  if (map != map_ || to_goal_.cells().empty()) {  // a new map: rebuild both path tables
    map_ = map;
    std::vector<grid::Cell> goal(static_cast<size_t>(S) * S, grid::Cell::kBlocked), lava = goal;
    for (int y = 1; y <= N; ++y)
      for (int x = 1; x <= N; ++x) {
        const bool l = map_[(y - 1) * N + (x - 1)] != 0;
        const bool g = x == LavaCrossing::kGoalX && y == LavaCrossing::kGoalY;
        goal[y * S + x] = g ? grid::Cell::kTarget : l ? grid::Cell::kBlocked : grid::Cell::kFree;
        lava[y * S + x] = l ? grid::Cell::kTarget : g ? grid::Cell::kBlocked : grid::Cell::kFree;
      }
    to_goal_ = grid::HeadingPaths(S, S, std::move(goal));
    to_lava_paths_ = grid::HeadingPaths(S, S, std::move(lava));
  }

  ActionDist out;
  out.probs.assign(LavaCrossing::kNumActions, 0.0f);
  const bool terminal = map_[(p.y - 1) * N + (p.x - 1)] || (p.x == LavaCrossing::kGoalX && p.y == LavaCrossing::kGoalY);
  int a = -1, slip_a = -1;
  if (!terminal) {
    if (to_lava_) a = to_lava_paths_.best_action(p);
    if (a < 0) {
      a = to_goal_.best_action(p);  // no lava reachable (no rivers): the goal after all
      if (cfg_.slip > 0.0) slip_a = to_lava_paths_.best_action(p);
      if (cfg_.mistakes > 0.0) {
        // A hash of the student's egocentric view (the cell types it shows, as in student_obs):
        // every state that looks the same to the student gets the same mistake.
        uint64_t h = 0x243f6a8885a308d3ULL;
        for (int row = 0; row < LavaCrossing::kView; ++row)
          for (int col = 0; col < LavaCrossing::kView; ++col) {
            int wx = 0, wy = 0;
            grid::view_to_world(p, LavaCrossing::kView, col, row, wx, wy);
            const int type = LavaCrossing::is_wall(wx, wy)                               ? LavaCrossing::kWall
                             : map_[(wy - 1) * N + (wx - 1)]                               ? LavaCrossing::kLava
                             : wx == LavaCrossing::kGoalX && wy == LavaCrossing::kGoalY ? LavaCrossing::kGoal
                                                                                          : LavaCrossing::kFloor;
            h = mix64(h ^ static_cast<uint64_t>((row * LavaCrossing::kView + col) * LavaCrossing::kCellTypes + type));
          }
        if (static_cast<double>(h >> 11) * 0x1.0p-53 < cfg_.mistakes)
          a = static_cast<int>(mix64(h) % LavaCrossing::kNumActions), slip_a = -1;
      }
    }
  }
  if (a < 0) {  // terminal (or, impossible for generated maps, no path): nothing to teach
    std::fill(out.probs.begin(), out.probs.end(), 1.0f / LavaCrossing::kNumActions);
  } else if (slip_a >= 0 && slip_a != a) {
    out.probs[a] = static_cast<float>(1.0 - cfg_.slip);
    out.probs[slip_a] = static_cast<float>(cfg_.slip);
  } else {
    out.probs[a] = 1.0f;
  }
  return out;
}

}  // namespace tgrl::envs
