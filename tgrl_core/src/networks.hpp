// Networks (private header: includes torch). The paper's recurrent actor/critic:
//   x_t = [fc_a(a_{t-1}), enc(o_t)] -> LSTM -> [h_t, enc_cur(o_t)] -> MLP -> output
// enc is an FC embedding for vectors or a small CNN (8-16-32 channels, kernel 2, stride 2) for
// images; a feed-forward variant drops the LSTM and the action input. A critic of continuous
// actions takes the action as an `extra` input of the MLP head: [h_t, enc_cur(o_t), a_t] -> MLP.
#pragma once
#include <torch/torch.h>

#include <string>
#include <vector>

#include "tgrl_core/config.hpp"
#include "tgrl_core/types.hpp"

namespace tgrl {

struct NetConfig {
  bool recurrent = true;
  int64_t lstm = 128;
  int64_t obs_embed = 16;
  int64_t action_embed = 16;
  std::vector<int64_t> mlp{128, 128};
  static NetConfig from(ConfigReader r) { return from(std::move(r), NetConfig{}); }
  /// Reads the keys with `defaults` for the absent ones.
  static NetConfig from(ConfigReader r, NetConfig defaults);
};

/// Packed inputs of a SequenceBatch as tensors (built once per update, shared by all networks).
struct PackedInput {
  torch::Tensor obs;          // [N, obs shape...]
  torch::Tensor prev_action;  // [N, action input size] (one-hot for discrete)
  torch::Tensor batch_sizes;  // [T] int64, non-increasing
};

class SeqNetImpl : public torch::nn::Module {
 public:
  /// `extra_in` > 0: the MLP head also takes that many extra inputs (see head_with).
  /// `head_groups` > 1: that many independent MLP heads on the shared trunk, output column j
  /// coming from head j % head_groups (so twin critic columns 2k, 2k+1 come from different MLPs
  /// and clipped double-Q takes the minimum of two independently fit estimates).
  SeqNetImpl(const ObsSpec& obs, int64_t action_in, int64_t out, const NetConfig& cfg, int64_t extra_in = 0,
             int64_t head_groups = 1);
  /// Whole packed batch -> [N, out], zero initial state, no compute on padding (no extra input).
  torch::Tensor forward(const PackedInput& in);
  /// The MLP head's history input [h_t, enc_cur(o_t)] for every position: [N, F].
  torch::Tensor trunk(const PackedInput& in);
  /// The MLP head on trunk rows and the extra input: [R, F] x [R, extra_in] -> [R, out].
  torch::Tensor head_with(const torch::Tensor& trunk_rows, const torch::Tensor& extra);
  /// Freezes (false) or unfreezes the MLP head's parameters: a pass through a frozen head
  /// back-propagates to its inputs only (an actor's gradient through a critic).
  void set_head_requires_grad(bool on);
  /// One step for acting: obs [1, ...], prev_action [1, A]; `state` is updated in place.
  torch::Tensor step(const torch::Tensor& obs, const torch::Tensor& prev_action,
                     std::tuple<torch::Tensor, torch::Tensor>& state);
  std::tuple<torch::Tensor, torch::Tensor> initial_state() const;

 private:
  torch::Tensor encode_conv(const torch::Tensor& obs);
  torch::Tensor packed_lstm(const torch::Tensor& x, const torch::Tensor& batch_sizes);
  torch::Tensor head_input(const torch::Tensor& rnn_out, const torch::Tensor& conv_or_obs);
  torch::Tensor head(const torch::Tensor& rnn_out, const torch::Tensor& conv_or_obs);
  torch::Tensor run_mlp(const torch::Tensor& x);
  bool image_, recurrent_;
  std::vector<int64_t> image_shape_;  // C, H, W of an image observation
  int64_t lstm_size_;
  torch::nn::Sequential conv_{nullptr};
  torch::nn::Linear obs_fc_{nullptr}, cur_fc_{nullptr}, act_fc_{nullptr};
  torch::nn::LSTM lstm_{nullptr};
  std::vector<torch::nn::Sequential> mlps_;  // head_groups MLPs ("mlp", "mlp1", ...)
};
TORCH_MODULE(SeqNet);

/// Polyak averaging: target <- (1 - tau) target + tau source.
void soft_update(torch::nn::Module& target, const torch::nn::Module& source, double tau);
void hard_update(torch::nn::Module& target, const torch::nn::Module& source);
/// hard_update for a target whose observation layers (`cur_fc`, `obs_fc`) take more inputs than the
/// source's: those weights get the source's columns first and zeros for the extra inputs, so the
/// target computes what the source does whatever the extra inputs hold; every other parameter is
/// copied. Throws std::invalid_argument for any other difference in names or shapes.
void widen_update(torch::nn::Module& target, const torch::nn::Module& source);

/// Tensor view of a float vector (copied, so the source may go away).
torch::Tensor to_tensor(const Vec& v, std::vector<int64_t> shape);

}  // namespace tgrl
