#include "tgrl_core/replay_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <numeric>
#include <ostream>
#include <string>

namespace tgrl {

ReplayBuffer::ReplayBuffer(int64_t obs_size, int64_t action_size, int64_t dist_size, ReplayConfig cfg)
    : obs_size_(obs_size), action_size_(action_size), dist_size_(dist_size), cfg_(cfg) {
  if (cfg_.her_ratio < 0 || cfg_.her_ratio > 1) throw std::invalid_argument("replay: her_ratio must be in [0, 1]");
  if (cfg_.her_ratio > 0) {
    const GoalSpace& g = cfg_.goals;
    if (!g.valid()) throw std::invalid_argument("replay: her_ratio > 0 needs a goal space (goal and achieved goal in the observation)");
    auto inside = [&](int64_t off) { return off >= 0 && off + g.size <= obs_size_; };
    bool ok = inside(g.achieved_offset);
    for (int64_t off : g.goal_offsets) ok = ok && inside(off);
    if (!ok) throw std::invalid_argument("replay: the goal space lies outside the observation of " + std::to_string(obs_size_) + " values");
  }
}

namespace {
void check_finite(const Vec& v, const char* what) {
  for (float x : v)
    if (!std::isfinite(x)) throw InvalidInput(std::string("episode ") + what + " holds a non-finite value");
}
}  // namespace

void ReplayBuffer::add(Episode ep) {
  const int64_t L = ep.length();
  if (L < 1) throw InvalidInput("episode has no steps");
  if (static_cast<int64_t>(ep.obs.size()) != (L + 1) * obs_size_)
    throw InvalidInput("episode obs: expected " + std::to_string((L + 1) * obs_size_) + " floats, got " +
                       std::to_string(ep.obs.size()));
  if (static_cast<int64_t>(ep.teacher.size()) != (L + 1) * dist_size_)
    throw InvalidInput("episode teacher labels: expected " + std::to_string((L + 1) * dist_size_) +
                       " floats, got " + std::to_string(ep.teacher.size()));
  if (static_cast<int64_t>(ep.actions.size()) != L * action_size_)
    throw InvalidInput("episode actions: expected " + std::to_string(L * action_size_) + " floats, got " +
                       std::to_string(ep.actions.size()));
  check_finite(ep.obs, "obs");
  check_finite(ep.teacher, "teacher labels");
  check_finite(ep.actions, "actions");
  check_finite(ep.rewards, "rewards");
  steps_ += L;
  episodes_.push_back(std::move(ep));
  while (steps_ > cfg_.capacity_steps && episodes_.size() > 1) {
    steps_ -= episodes_.front().length();
    episodes_.pop_front();
  }
}

SequenceBatch ReplayBuffer::sample(int64_t batch, double gamma, std::mt19937_64& rng) const {
  if (episodes_.empty()) throw std::logic_error("ReplayBuffer::sample on an empty buffer");
  std::vector<std::array<int64_t, 3>> seqs;
  // Estimator weights per step (Proposition 3 needs sum_i w_i x_i to estimate E_episode[sum_t x_t]
  // for every per-step quantity x_t, not only for a constant): w = 1 / (B * P(step t of episode e is
  // in one draw) * number of episodes). A window covers step t only if it starts in
  // [t - window + 1, t], so the first steps of an episode, where gamma^t is largest, are drawn less
  // often than the middle ones and weigh more.
  std::vector<std::vector<double>> weights;
  // Hindsight goals ("future"): drawn after the sequences, and only when on, so runs without HER
  // consume the RNG exactly as before.
  auto pack_relabelled = [&]() {
    std::vector<int64_t> goal_from(seqs.size(), -1);
    if (cfg_.her_ratio > 0) {
      std::bernoulli_distribution relabel(cfg_.her_ratio);
      for (size_t i = 0; i < seqs.size(); ++i) {
        if (!relabel(rng)) continue;
        const int64_t L = episodes_[seqs[i][0]].length();
        goal_from[i] = std::uniform_int_distribution<int64_t>(seqs[i][1] + 1, L)(rng);
      }
    }
    return pack_weighted(seqs, gamma, weights, goal_from);
  };
  seqs.reserve(batch);
  const double B = static_cast<double>(batch);
  if (cfg_.window <= 0 || cfg_.window_per_episode) {
    // Episodes uniformly; a window (if any) uniformly within the episode: one of L - n + 1 starts,
    // of which c_t = min(t, L - n) - max(0, t - n + 1) + 1 cover step t.
    std::uniform_int_distribution<int64_t> pick(0, num_episodes() - 1);
    for (int64_t b = 0; b < batch; ++b) {
      const int64_t e = pick(rng), L = episodes_[e].length();
      const int64_t n = cfg_.window > 0 ? std::min(cfg_.window, L) : L;
      const int64_t start = n < L ? std::uniform_int_distribution<int64_t>(0, L - n)(rng) : 0;
      seqs.push_back({e, start, n});
      std::vector<double> w(n);
      for (int64_t k = 0; k < n; ++k) {
        const int64_t t = start + k, cover = std::min(t, L - n) - std::max<int64_t>(0, t - n + 1) + 1;
        w[k] = static_cast<double>(L - n + 1) / (static_cast<double>(cover) * B);
      }
      weights.push_back(std::move(w));
    }
    return pack_relabelled();
  }
  // Windows start at a step drawn uniformly over all stored steps (and stop at the episode's end):
  // c_t = min(t + 1, window) of the stored steps start a window that covers step t.
  std::vector<int64_t> cum(episodes_.size());
  int64_t acc = 0;
  for (size_t i = 0; i < episodes_.size(); ++i) cum[i] = (acc += episodes_[i].length());
  std::uniform_int_distribution<int64_t> pick(0, acc - 1);
  const double mean_len = static_cast<double>(acc) / static_cast<double>(episodes_.size());
  for (int64_t b = 0; b < batch; ++b) {
    const int64_t g = pick(rng);
    const int64_t e = std::upper_bound(cum.begin(), cum.end(), g) - cum.begin();
    const int64_t start = g - (cum[e] - episodes_[e].length());
    const int64_t n = std::min(cfg_.window, episodes_[e].length() - start);
    seqs.push_back({e, start, n});
    std::vector<double> w(n);
    for (int64_t k = 0; k < n; ++k)
      w[k] = mean_len / (static_cast<double>(std::min(start + k + 1, cfg_.window)) * B);
    weights.push_back(std::move(w));
  }
  return pack_relabelled();
}

SequenceBatch ReplayBuffer::pack(const std::vector<std::array<int64_t, 3>>& seqs, double gamma,
                                 const std::vector<double>& weights) const {
  return pack(seqs, gamma, weights, std::vector<int64_t>(seqs.size(), -1));
}

SequenceBatch ReplayBuffer::pack(const std::vector<std::array<int64_t, 3>>& seqs, double gamma,
                                 const std::vector<double>& weights, const std::vector<int64_t>& goal_from) const {
  if (weights.size() != seqs.size()) throw std::invalid_argument("pack: one weight per sequence");
  std::vector<std::vector<double>> per_step;
  for (size_t i = 0; i < seqs.size(); ++i)
    per_step.emplace_back(static_cast<size_t>(std::max<int64_t>(0, seqs[i][2])), weights[i]);
  return pack_weighted(seqs, gamma, per_step, goal_from);
}

SequenceBatch ReplayBuffer::pack_weighted(const std::vector<std::array<int64_t, 3>>& seqs_in, double gamma,
                                          const std::vector<std::vector<double>>& weights_in,
                                          const std::vector<int64_t>& goal_from_in) const {
  if (weights_in.size() != seqs_in.size() || goal_from_in.size() != seqs_in.size())
    throw std::invalid_argument("pack: one weight list and one goal index per sequence");
  for (size_t i = 0; i < seqs_in.size(); ++i)
    if (static_cast<int64_t>(weights_in[i].size()) != seqs_in[i][2])
      throw std::invalid_argument("pack: one weight per step of each sequence");
  // Longest first, as PackedSequence requires; ties keep sampling order (stable, deterministic).
  std::vector<size_t> order(seqs_in.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return seqs_in[a][2] > seqs_in[b][2]; });
  std::vector<std::array<int64_t, 3>> seqs;
  std::vector<std::vector<double>> weights;
  std::vector<int64_t> goal_from;
  for (size_t i : order) {
    seqs.push_back(seqs_in[i]), weights.push_back(weights_in[i]), goal_from.push_back(goal_from_in[i]);
    if (goal_from.back() >= 0) {
      if (!cfg_.goals.valid()) throw std::invalid_argument("pack: relabelling needs a goal space");
      if (goal_from.back() > episodes_[seqs.back()[0]].length())
        throw std::out_of_range("pack: goal index past the episode's end");
    }
  }
  const GoalSpace& gs = cfg_.goals;
  // The goal sequence b is relabelled to (the achieved goal at obs index goal_from[b]), or null.
  auto new_goal = [&](size_t b) -> const float* {
    if (goal_from[b] < 0) return nullptr;
    return episodes_[seqs[b][0]].obs.data() + goal_from[b] * obs_size_ + gs.achieved_offset;
  };
  SequenceBatch out;
  out.num_sequences = static_cast<int64_t>(seqs.size());
  const int64_t T = seqs.empty() ? 0 : seqs.front()[2] + 1;  // positions per sequence: n + 1
  // Packed position of (sequence b, step k) = offset[k] + b, because lengths are non-increasing.
  std::vector<int64_t> offset(T + 1, 0);
  for (int64_t k = 0; k < T; ++k) {
    int64_t bs = 0;
    for (auto& s : seqs) bs += (s[2] + 1 > k);
    out.batch_sizes.push_back(bs);
    offset[k + 1] = offset[k] + bs;
  }
  const int64_t N = offset[T];
  out.obs.assign(N * obs_size_, 0.f);
  out.prev_action.assign(N * action_size_, 0.f);
  out.has_prev.assign(N, 0.f);
  out.teacher.assign(N * dist_size_, 0.f);
  for (size_t b = 0; b < seqs.size(); ++b) {
    const Episode& ep = episodes_[seqs[b][0]];
    const int64_t start = seqs[b][1], n = seqs[b][2];
    for (int64_t k = 0; k <= n; ++k) {
      const int64_t p = offset[k] + static_cast<int64_t>(b), t = start + k;
      std::copy_n(ep.obs.begin() + t * obs_size_, obs_size_, out.obs.begin() + p * obs_size_);
      if (const float* g = new_goal(b))
        for (int64_t off : gs.goal_offsets) std::copy_n(g, gs.size, out.obs.begin() + p * obs_size_ + off);
      std::copy_n(ep.teacher.begin() + t * dist_size_, dist_size_, out.teacher.begin() + p * dist_size_);
      if (t > 0) {
        out.has_prev[p] = 1.f;
        std::copy_n(ep.actions.begin() + (t - 1) * action_size_, action_size_,
                    out.prev_action.begin() + p * action_size_);
      }
    }
  }
  // Transitions in packed order of h_t as well.
  for (int64_t k = 0; k + 1 < T; ++k) {
    for (size_t b = 0; b < seqs.size(); ++b) {
      const int64_t n = seqs[b][2];
      if (k >= n) continue;
      const Episode& ep = episodes_[seqs[b][0]];
      const int64_t t = seqs[b][1] + k;
      out.cur.push_back(offset[k] + static_cast<int64_t>(b));
      out.next.push_back(offset[k + 1] + static_cast<int64_t>(b));
      for (int64_t j = 0; j < action_size_; ++j) out.action.push_back(ep.actions[t * action_size_ + j]);
      double r = ep.rewards[t];
      if (const float* g = new_goal(b)) {
        const float* next = ep.obs.data() + (t + 1) * obs_size_;
        const float* ach = next + gs.achieved_offset;
        r += gs.reward(ach, g) - gs.reward(ach, next + gs.goal_offsets.front());
      }
      out.reward.push_back(static_cast<float>(r));
      out.done.push_back((ep.terminated && t == ep.length() - 1) ? 1.f : 0.f);
      out.gamma_t.push_back(static_cast<float>(std::pow(gamma, static_cast<double>(t))));
      out.weight.push_back(static_cast<float>(weights[b][k]));
      out.policy.push_back(static_cast<int64_t>(ep.policy));
    }
  }
  return out;
}

namespace {
template <class T>
void put(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T get(std::istream& is) {
  T v{};
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!is) throw std::runtime_error("replay buffer: truncated data");
  return v;
}
void put_vec(std::ostream& os, const Vec& v) {
  put<uint64_t>(os, v.size());
  os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
}
Vec get_vec(std::istream& is) {
  const auto n = get<uint64_t>(is);
  if (n > (uint64_t(1) << 34)) throw std::runtime_error("replay buffer: corrupt vector size");
  Vec v(n);
  is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(float)));
  if (!is) throw std::runtime_error("replay buffer: truncated data");
  return v;
}
constexpr uint32_t kMagic = 0x54475242;  // "TGRB"
}  // namespace

void ReplayBuffer::save(std::ostream& os) const {
  put(os, kMagic);
  put<int64_t>(os, obs_size_);
  put<int64_t>(os, action_size_);
  put<int64_t>(os, dist_size_);
  put<uint64_t>(os, episodes_.size());
  for (const auto& e : episodes_) {
    put_vec(os, e.obs);
    put_vec(os, e.teacher);
    put_vec(os, e.actions);
    put_vec(os, e.rewards);
    put<uint8_t>(os, static_cast<uint8_t>(e.terminated | (e.truncated << 1) | (e.success << 2)));
    put<int32_t>(os, static_cast<int32_t>(e.policy));
  }
}

void ReplayBuffer::load(std::istream& is) {
  if (get<uint32_t>(is) != kMagic) throw std::runtime_error("replay buffer: bad magic");
  if (get<int64_t>(is) != obs_size_ || get<int64_t>(is) != action_size_ || get<int64_t>(is) != dist_size_)
    throw std::runtime_error("replay buffer: saved sizes do not match this configuration");
  const auto n = get<uint64_t>(is);
  episodes_.clear();
  steps_ = 0;
  for (uint64_t i = 0; i < n; ++i) {
    Episode e;
    e.obs = get_vec(is);
    e.teacher = get_vec(is);
    e.actions = get_vec(is);
    e.rewards = get_vec(is);
    const auto flags = get<uint8_t>(is);
    e.terminated = flags & 1;
    e.truncated = flags & 2;
    e.success = flags & 4;
    e.policy = static_cast<PolicyId>(get<int32_t>(is));
    steps_ += e.length();
    episodes_.push_back(std::move(e));
  }
}

}  // namespace tgrl
