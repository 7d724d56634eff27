#include "tgrl_envs/tiger_door.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "random_bits.hpp"
#include "tgrl_envs/gridworld.hpp"

namespace tgrl::envs {

namespace {

// Absolute moves, indexed by action: up, right, down, left.
constexpr int kDx[TigerDoor::kNumActions] = {0, 1, 0, -1};
constexpr int kDy[TigerDoor::kNumActions] = {-1, 0, 1, 0};

constexpr char kWho[] = "tiger_door";
constexpr char kOracle[] = "tiger_door oracle";

// Tiger Door's own colours; walls, floor, agent and goal are the shared grid colours.
constexpr grid::Rgb kButtonColour{1.0f, 0.4f, 0.7f};
constexpr grid::Rgb kDoorUnknown{1.0f, 1.0f, 0.0f};
constexpr grid::Rgb kTrapColour{0.0f, 0.0f, 1.0f};

// The colour of cell c in the (noiseless) picture. The agent is drawn over whatever it stands on.
grid::Rgb cell_colour(GridCell c, GridCell agent, bool lit, int goal) {
  if (c == agent) return grid::kAgentColour;
  if (TigerDoor::is_wall(c)) return grid::kWallColour;
  if (c == TigerDoor::kButton) return kButtonColour;
  for (int d = 0; d < 2; ++d)
    if (c == TigerDoor::kDoors[d]) return !lit ? kDoorUnknown : (d == goal ? grid::kGoalColour : kTrapColour);
  return grid::kFloorColour;
}

static_assert(TigerDoor::kTile == grid::kTile, "Tiger Door draws with the shared tile size");

}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration

TigerDoorConfig TigerDoorConfig::from(ConfigReader& r) {
  TigerDoorConfig c;
  grid::read_common_keys(r, c);
  return c;
}

TigerDoorOracleConfig TigerDoorOracleConfig::from(ConfigReader& r) {
  TigerDoorOracleConfig c;
  c.success_rate = r.get_double("success_rate", c.success_rate, 0.0, 1.0);
  return c;
}

// ---------------------------------------------------------------------------------------------
// The map

const std::array<const char*, TigerDoor::kSize>& TigerDoor::layout() {
  static const std::array<const char*, kSize> rows = {
      "#######",  //
      "#A#####",  //
      "#.#..D#",  //
      "#...###",  //
      "#B#..D#",  //
      "#######",  //
      "#######",  //
  };
  return rows;
}

bool TigerDoor::is_wall(GridCell c) {
  if (c.x < 0 || c.y < 0 || c.x >= kSize || c.y >= kSize) return true;
  return layout()[c.y][c.x] == '#';
}

int TigerDoor::cell_index(GridCell c) {
  if (c.x < 1 || c.y < 1 || c.x > kInterior || c.y > kInterior)
    throw std::out_of_range("tiger_door: cell outside the interior");
  return (c.y - 1) * kInterior + (c.x - 1);
}

GridCell TigerDoor::move(GridCell c, int action) {
  if (action < 0 || action >= kNumActions) throw std::out_of_range("tiger_door: action index");
  const GridCell next{c.x + kDx[action], c.y + kDy[action]};
  return is_wall(next) ? c : next;
}

// ---------------------------------------------------------------------------------------------
// The environment

TigerDoor::TigerDoor(TigerDoorConfig cfg) : cfg_(cfg) {
  if (!(cfg_.noise >= 0.0 && cfg_.noise <= 1.0))
    throw std::invalid_argument("tiger_door: noise must be in [0, 1]");
  if (cfg_.max_steps < 1) throw std::invalid_argument("tiger_door: max_steps must be >= 1");
}

ObsSpec TigerDoor::student_obs_spec() const {
  if (cfg_.obs == TigerDoorConfig::Obs::Vector) return {{kObsSize}};
  return {{3, kPixels, kPixels}};
}

ActionSpec TigerDoor::action_spec() const {
  ActionSpec s;
  s.kind = ActionSpec::Kind::Discrete;
  s.n = kNumActions;
  return s;
}

Observation TigerDoor::reset(uint64_t seed) {
  rng_.seed(seed);
  goal_ = static_cast<int>(rng_() >> 63);  // the top bit: 50/50
  agent_ = kStart;
  lit_ = false;
  steps_ = 0;
  started_ = true;
  done_ = false;
  return observe();
}

StepResult TigerDoor::step(const Vec& action) {
  if (!started_) throw std::logic_error("tiger_door: step() called before reset()");
  if (done_) throw std::logic_error("tiger_door: step() called after the episode ended; call reset()");
  const int a = grid::parse_discrete_action(action, kNumActions, kWho);  // throws before anything changes

  agent_ = move(agent_, a);
  ++steps_;
  if (agent_ == kButton) lit_ = true;  // stays lit for the rest of the episode

  StepResult res;
  res.reward = -2.0;  // every step costs, the one entering a door included
  if (agent_ == kDoors[goal_]) {
    res.reward += 100.0;
    res.terminated = true;
    res.success = true;
  } else if (agent_ == kDoors[1 - goal_]) {
    res.reward -= 100.0;
    res.terminated = true;
  }
  res.truncated = !res.terminated && steps_ >= cfg_.max_steps;
  done_ = res.terminated || res.truncated;
  res.obs = observe();
  return res;
}

Observation TigerDoor::observe() {
  Observation o;
  o.teacher = teacher_obs();
  o.student = student_obs();
  return o;
}

Vec TigerDoor::teacher_obs() const {
  Vec v(kObsSize, 0.0f);
  v[cell_index(agent_)] = 1.0f;
  v[kGoalOffset + goal_] = 1.0f;
  v[kTrapOffset + (1 - goal_)] = 1.0f;
  v[kLitOffset] = lit_ ? 1.0f : 0.0f;
  return v;
}

Vec TigerDoor::student_obs() {
  if (cfg_.obs == TigerDoorConfig::Obs::Vector) {
    Vec v = teacher_obs();
    if (!lit_) std::fill(v.begin() + kGoalOffset, v.begin() + kLitOffset, 0.0f);  // hide goal/trap
    return v;
  }

  return picture().to_chw(cfg_.noise, rng_);
}

grid::TileImage TigerDoor::picture() const {
  grid::TileImage img(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) img.fill_cell(x, y, cell_colour({x, y}, agent_, lit_, goal_));
  return img;
}

void TigerDoor::render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const {
  picture().to_rgb8(rgb, width, height);
}

// ---------------------------------------------------------------------------------------------
// The teacher

TigerDoorOracle::TigerDoorOracle(TigerDoorOracleConfig cfg) : cfg_(cfg) {
  if (!(cfg_.success_rate >= 0.0 && cfg_.success_rate <= 1.0))
    throw std::invalid_argument("tiger_door oracle: success_rate must be in [0, 1]");

  // Breadth-first search backwards from each door over the known map; the other door is a wall.
  for (int d = 0; d < 2; ++d) {
    auto& dist = dist_[d];
    for (auto& row : dist) row.fill(-1);
    const GridCell target = TigerDoor::kDoors[d], blocked = TigerDoor::kDoors[1 - d];
    std::deque<GridCell> queue{target};
    dist[target.y][target.x] = 0;
    while (!queue.empty()) {
      const GridCell c = queue.front();
      queue.pop_front();
      for (int a = 0; a < TigerDoor::kNumActions; ++a) {
        const GridCell n{c.x + kDx[a], c.y + kDy[a]};
        if (TigerDoor::is_wall(n) || n == blocked || dist[n.y][n.x] >= 0) continue;
        dist[n.y][n.x] = dist[c.y][c.x] + 1;
        queue.push_back(n);
      }
    }
  }
}

void TigerDoorOracle::reset(uint64_t seed) {
  // A stream of its own: seeding with the env's seed unchanged would replay the env's draws.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  wrong_door_ = uniform01(rng) >= cfg_.success_rate;  // never with p = 1, always with p = 0
}

ActionDist TigerDoorOracle::act(const Vec& obs) {
  if (obs.size() != static_cast<size_t>(TigerDoor::kObsSize))
    throw InvalidInput("tiger_door oracle: expected a 30-float observation, got " +
                       std::to_string(obs.size()));
  for (float x : obs)
    if (!std::isfinite(x)) throw InvalidInput("tiger_door oracle: observation is not finite");
  const int cell = grid::decode_one_hot(obs, 0, TigerDoor::kInterior * TigerDoor::kInterior, kOracle, "agent one-hot");
  const int goal = grid::decode_one_hot(obs, TigerDoor::kGoalOffset, 2, kOracle, "goal one-hot");
  const GridCell agent{cell % TigerDoor::kInterior + 1, cell / TigerDoor::kInterior + 1};
  if (TigerDoor::is_wall(agent)) throw InvalidInput("tiger_door oracle: agent inside a wall");

  const auto& dist = dist_[wrong_door_ ? 1 - goal : goal];
  const int here = dist[agent.y][agent.x];
  ActionDist out;
  out.probs.assign(TigerDoor::kNumActions, 0.0f);
  int n_best = 0;
  if (here > 0) {
    // Moves into walls keep the agent in place, so they never lower the distance.
    for (int a = 0; a < TigerDoor::kNumActions; ++a) {
      const GridCell n = TigerDoor::move(agent, a);
      if (n != agent && dist[n.y][n.x] == here - 1) {
        out.probs[a] = 1.0f;
        ++n_best;
      }
    }
  }
  if (n_best == 0) {  // at a door: nothing left to teach
    std::fill(out.probs.begin(), out.probs.end(), 1.0f);
    n_best = TigerDoor::kNumActions;
  }
  for (auto& p : out.probs) p /= static_cast<float>(n_best);
  return out;
}

}  // namespace tgrl::envs
