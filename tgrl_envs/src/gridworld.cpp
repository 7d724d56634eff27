#include "tgrl_envs/gridworld.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "random_bits.hpp"

namespace tgrl::envs::grid {

void view_to_world(const Pose& p, int view, int col, int row, int& wx, int& wy) {
  const int ahead = view - 1 - row, right = col - view / 2;
  const int rd = turn_right(p.dir);
  wx = p.x + ahead * kDx[p.dir] + right * kDx[rd];
  wy = p.y + ahead * kDy[p.dir] + right * kDy[rd];
}

int parse_discrete_action(const Vec& action, int n, const char* who) {
  if (action.size() != 1)
    throw InvalidInput(std::string(who) + ": an action is 1 float (the index 0.." + std::to_string(n - 1) +
                       "), got " + std::to_string(action.size()));
  const float a = action[0];
  if (!std::isfinite(a)) throw InvalidInput(std::string(who) + ": action is not finite");
  if (a != std::floor(a) || a < 0.0f || a >= static_cast<float>(n))
    throw InvalidInput(std::string(who) + ": action must be an integer in 0.." + std::to_string(n - 1) +
                       ", got " + std::to_string(a));
  return static_cast<int>(a);
}

int decode_one_hot(const Vec& v, size_t begin, int n, const char* who, const char* what) {
  int hot = -1;
  for (int i = 0; i < n; ++i) {
    const float x = v[begin + i];
    if (x == 1.0f) {
      if (hot >= 0) throw InvalidInput(std::string(who) + ": " + what + " has several hot entries");
      hot = i;
    } else if (x != 0.0f) {
      throw InvalidInput(std::string(who) + ": " + what + " is not a 0/1 one-hot");
    }
  }
  if (hot < 0) throw InvalidInput(std::string(who) + ": " + what + " is all zeros");
  return hot;
}

// ---------------------------------------------------------------------------------------------
// Pictures

void TileImage::fill_cell(int cx, int cy, Rgb c) {
  for (int y = 0; y < kTile; ++y)
    for (int x = 0; x < kTile; ++x)
      px[static_cast<size_t>(cy * kTile + y) * width() + cx * kTile + x] = c;
}

void TileImage::draw_agent(int cx, int cy, int dir) {
  // u: pixels along the heading (0 at the back), v: distance of the pixel centre from the tile's
  // centre line. The triangle widens from the tip (front) to the back edge.
  for (int y = 0; y < kTile; ++y)
    for (int x = 0; x < kTile; ++x) {
      int u = 0;
      double v = 0.0;
      switch (dir) {
        case 0: u = x, v = y + 0.5 - kTile / 2.0; break;
        case 1: u = y, v = x + 0.5 - kTile / 2.0; break;
        case 2: u = kTile - 1 - x, v = y + 0.5 - kTile / 2.0; break;
        default: u = kTile - 1 - y, v = x + 0.5 - kTile / 2.0; break;
      }
      if (std::abs(v) <= (kTile - u) * 0.5)
        px[static_cast<size_t>(cy * kTile + y) * width() + cx * kTile + x] = kAgentColour;
    }
}

Vec TileImage::to_chw(double noise, std::mt19937_64& rng) const {
  const size_t plane = px.size();
  Vec out(3 * plane);
  for (size_t i = 0; i < plane; ++i) {
    out[i] = px[i].r;
    out[plane + i] = px[i].g;
    out[2 * plane + i] = px[i].b;
  }
  if (noise > 0.0) {
    // Box-Muller from raw generator bits (the same numbers with every standard library).
    constexpr double kTwoPi = 6.283185307179586476925;
    for (size_t i = 0; i < out.size(); i += 2) {
      const double r = std::sqrt(-2.0 * std::log(1.0 - uniform01(rng)));  // 1 - u in (0, 1]
      const double t = kTwoPi * uniform01(rng);
      out[i] = static_cast<float>(std::clamp(out[i] + noise * r * std::cos(t), 0.0, 1.0));
      if (i + 1 < out.size())
        out[i + 1] = static_cast<float>(std::clamp(out[i + 1] + noise * r * std::sin(t), 0.0, 1.0));
    }
  }
  return out;
}

std::vector<uint8_t> TileImage::to_rgb8() const {
  std::vector<uint8_t> out(3 * px.size());
  auto byte = [](float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  for (size_t i = 0; i < px.size(); ++i) {
    out[3 * i] = byte(px[i].r);
    out[3 * i + 1] = byte(px[i].g);
    out[3 * i + 2] = byte(px[i].b);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Shortest paths

HeadingPaths::HeadingPaths(int w, int h, std::vector<Cell> cells) : w_(w), h_(h), cells_(std::move(cells)) {
  if (w <= 0 || h <= 0 || cells_.size() != static_cast<size_t>(w) * h)
    throw std::invalid_argument("HeadingPaths: map size mismatch");
  // Breadth-first search backwards from every pose on a target cell.
  dist_.assign(static_cast<size_t>(w) * h * 4, -1);
  std::deque<Pose> queue;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (cells_[y * w + x] == Cell::kTarget)
        for (int d = 0; d < 4; ++d) {
          dist_[index(x, y, d)] = 0;
          queue.push_back({x, y, d});
        }
  auto free_cell = [&](int x, int y) { return inside(x, y) && cells_[y * w_ + x] == Cell::kFree; };
  while (!queue.empty()) {
    const Pose s = queue.front();
    queue.pop_front();
    const int ds = dist_[index(s.x, s.y, s.dir)];
    // Poses that reach s in one action: a turn on s's own cell (if it is free), or a forward
    // step from the cell behind s (if that is free).
    Pose preds[3] = {{s.x, s.y, turn_right(s.dir)},  // turn left from there gives s.dir
                     {s.x, s.y, turn_left(s.dir)},   // turn right from there gives s.dir
                     {s.x - kDx[s.dir], s.y - kDy[s.dir], s.dir}};
    for (int k = 0; k < 3; ++k) {
      const Pose& p = preds[k];
      if (!free_cell(p.x, p.y)) continue;
      int& dp = dist_[index(p.x, p.y, p.dir)];
      if (dp >= 0) continue;
      dp = ds + 1;
      queue.push_back(p);
    }
  }
}

int HeadingPaths::distance(const Pose& p) const {
  if (!inside(p.x, p.y) || p.dir < 0 || p.dir > 3) throw std::out_of_range("HeadingPaths: pose off the map");
  return dist_[index(p.x, p.y, p.dir)];
}

Pose HeadingPaths::next(const Pose& p, int action) const {
  if (action < 0 || action >= kNumActions) throw std::out_of_range("HeadingPaths: action index");
  return step_pose(p, action, [&](int x, int y) { return !inside(x, y) || cells_[y * w_ + x] == Cell::kBlocked; });
}

int HeadingPaths::best_action(const Pose& p) const {
  const int here = distance(p);
  if (here <= 0) return -1;
  for (int a : {kForward, kTurnLeft, kTurnRight})
    if (distance(next(p, a)) == here - 1) return a;
  return -1;  // unreachable: a pose with a finite distance has a successor one closer
}

}  // namespace tgrl::envs::grid
