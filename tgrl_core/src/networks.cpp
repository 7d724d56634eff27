#include "networks.hpp"

namespace tgrl {

NetConfig NetConfig::from(ConfigReader r, NetConfig defaults) {
  NetConfig c = std::move(defaults);
  c.recurrent = r.get_bool("recurrent", c.recurrent);
  c.lstm = r.get_int("lstm", c.lstm, 1, 4096);
  c.obs_embed = r.get_int("obs_embed", c.obs_embed, 1, 4096);
  c.action_embed = r.get_int("action_embed", c.action_embed, 1, 4096);
  c.mlp = r.get_int_list("mlp", c.mlp, 1, 8192);
  r.finish();
  return c;
}

SeqNetImpl::SeqNetImpl(const ObsSpec& obs, int64_t action_in, int64_t out, const NetConfig& cfg, int64_t extra_in,
                       int64_t head_groups)
    : image_(obs.is_image()), recurrent_(cfg.recurrent), lstm_size_(cfg.lstm) {
  int64_t feat = obs.size();
  if (image_) image_shape_.assign(obs.shape.begin(), obs.shape.end());
  if (image_) {
    namespace F = torch::nn;
    conv_ = register_module(
        "conv", F::Sequential(F::Conv2d(F::Conv2dOptions(obs.shape[0], 8, 2).stride(2)), F::ReLU(),
                              F::Conv2d(F::Conv2dOptions(8, 16, 2).stride(2)), F::ReLU(),
                              F::Conv2d(F::Conv2dOptions(16, 32, 2).stride(2)), F::ReLU(), F::Flatten()));
    auto probe = conv_->forward(torch::zeros({1, obs.shape[0], obs.shape[1], obs.shape[2]}));
    feat = probe.size(1);
  }
  cur_fc_ = register_module("cur_fc", torch::nn::Linear(feat, cfg.obs_embed));
  int64_t head_in = cfg.obs_embed;
  if (recurrent_) {
    obs_fc_ = register_module("obs_fc", torch::nn::Linear(feat, cfg.obs_embed));
    act_fc_ = register_module("act_fc", torch::nn::Linear(action_in, cfg.action_embed));
    lstm_ = register_module(
        "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(cfg.obs_embed + cfg.action_embed, cfg.lstm)));
    head_in += cfg.lstm;
  }
  head_in += extra_in;
  if (head_groups < 1 || out % head_groups != 0)
    throw std::invalid_argument("SeqNet: " + std::to_string(out) + " outputs do not split into " +
                                std::to_string(head_groups) + " head groups");
  for (int64_t g = 0; g < head_groups; ++g) {
    int64_t in = head_in;
    auto mlp = register_module(g == 0 ? std::string("mlp") : "mlp" + std::to_string(g), torch::nn::Sequential());
    for (auto h : cfg.mlp) {
      mlp->push_back(torch::nn::Linear(in, h));
      mlp->push_back(torch::nn::ReLU());
      in = h;
    }
    mlp->push_back(torch::nn::Linear(in, out / head_groups));
    mlps_.push_back(mlp);
  }
}

torch::Tensor SeqNetImpl::run_mlp(const torch::Tensor& x) {
  if (mlps_.size() == 1) return mlps_[0]->forward(x);
  std::vector<torch::Tensor> outs;
  for (auto& m : mlps_) outs.push_back(m->forward(x));
  // [R, out/G] x G -> [R, out/G, G] -> [R, out]: column j from head j % G
  return torch::stack(outs, 2).reshape({x.size(0), -1});
}

torch::Tensor SeqNetImpl::encode_conv(const torch::Tensor& obs) {
  if (!image_) return obs.reshape({obs.size(0), -1});
  // The actor steps with flat [B, C*H*W] observations; the batch path gives [N, C, H, W].
  if (obs.dim() == 4) return conv_->forward(obs);
  return conv_->forward(obs.reshape({obs.size(0), image_shape_[0], image_shape_[1], image_shape_[2]}));
}

torch::Tensor SeqNetImpl::head_input(const torch::Tensor& rnn_out, const torch::Tensor& feat) {
  auto cur = torch::relu(cur_fc_->forward(feat));
  return rnn_out.defined() ? torch::cat({rnn_out, cur}, 1) : cur;
}

torch::Tensor SeqNetImpl::head(const torch::Tensor& rnn_out, const torch::Tensor& feat) {
  return run_mlp(head_input(rnn_out, feat));
}

torch::Tensor SeqNetImpl::head_with(const torch::Tensor& trunk_rows, const torch::Tensor& extra) {
  return run_mlp(extra.defined() ? torch::cat({trunk_rows, extra}, 1) : trunk_rows);
}

// LSTM over a packed (time-major, longest-first) batch with our own loop: libtorch 1.13's
// packed LSTM backward on CPU costs ~10x the padded one (each step's slice of the packed input
// back-propagates through a zero tensor of the whole input). Here the input projection is one
// matmul, split per step (whose backward is a single cat), and only the hidden state, a few
// rows wide, is sliced. Same equations and parameters as torch::nn::LSTM.
torch::Tensor SeqNetImpl::packed_lstm(const torch::Tensor& x, const torch::Tensor& batch_sizes) {
  const auto params = lstm_->named_parameters();
  const torch::Tensor w_ih = params["weight_ih_l0"], w_hh = params["weight_hh_l0"];
  const torch::Tensor b_ih = params["bias_ih_l0"], b_hh = params["bias_hh_l0"];
  const auto bs = batch_sizes.contiguous();
  const int64_t T = bs.size(0);
  const int64_t* bsp = bs.data_ptr<int64_t>();
  std::vector<int64_t> sizes(bsp, bsp + T);
  auto gx = torch::addmm(b_ih + b_hh, x, w_ih.t()).split_with_sizes(sizes, 0);
  const auto w_hh_t = w_hh.t();
  torch::Tensor h = torch::zeros({sizes[0], lstm_size_}, x.options());
  torch::Tensor c = torch::zeros({sizes[0], lstm_size_}, x.options());
  std::vector<torch::Tensor> outs;
  outs.reserve(T);
  for (int64_t t = 0; t < T; ++t) {
    if (sizes[t] < h.size(0)) {
      h = h.narrow(0, 0, sizes[t]);
      c = c.narrow(0, 0, sizes[t]);
    }
    auto gates = torch::addmm(gx[t], h, w_hh_t).chunk(4, 1);
    c = torch::sigmoid(gates[1]) * c + torch::sigmoid(gates[0]) * torch::tanh(gates[2]);
    h = torch::sigmoid(gates[3]) * torch::tanh(c);
    outs.push_back(h);
  }
  return torch::cat(outs, 0);
}

void SeqNetImpl::set_head_requires_grad(bool on) {
  for (auto& m : mlps_)
    for (auto& p : m->parameters()) p.requires_grad_(on);
}

torch::Tensor SeqNetImpl::forward(const PackedInput& in) { return run_mlp(trunk(in)); }

torch::Tensor SeqNetImpl::trunk(const PackedInput& in) {
  auto feat = encode_conv(in.obs);
  if (!recurrent_) return head_input(torch::Tensor(), feat);
  auto x = torch::cat({torch::relu(act_fc_->forward(in.prev_action)), torch::relu(obs_fc_->forward(feat))}, 1);
  return head_input(packed_lstm(x, in.batch_sizes), feat);
}

std::tuple<torch::Tensor, torch::Tensor> SeqNetImpl::initial_state() const {
  return {torch::zeros({1, 1, lstm_size_}), torch::zeros({1, 1, lstm_size_})};
}

torch::Tensor SeqNetImpl::step(const torch::Tensor& obs, const torch::Tensor& prev_action,
                               std::tuple<torch::Tensor, torch::Tensor>& state) {
  auto feat = encode_conv(obs);
  if (!recurrent_) return head(torch::Tensor(), feat);
  auto x = torch::cat({torch::relu(act_fc_->forward(prev_action)), torch::relu(obs_fc_->forward(feat))}, 1);
  auto res = lstm_->forward(x.unsqueeze(0), state);  // [T=1, B=1, in]
  state = std::get<1>(res);
  return head(std::get<0>(res).squeeze(0), feat);
}

void soft_update(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard ng;
  auto tp = target.parameters();
  auto sp = source.parameters();
  for (size_t i = 0; i < tp.size(); ++i) tp[i].mul_(1.0 - tau).add_(sp[i], tau);
}

void hard_update(torch::nn::Module& target, const torch::nn::Module& source) { soft_update(target, source, 1.0); }

void widen_update(torch::nn::Module& target, const torch::nn::Module& source) {
  torch::NoGradGuard ng;
  const auto sp = source.named_parameters();
  auto tp = target.named_parameters();
  if (tp.size() != sp.size()) throw std::invalid_argument("widen_update: the two networks have different parameters");
  for (auto& item : tp) {
    const torch::Tensor* s = sp.find(item.key());
    if (!s) throw std::invalid_argument("widen_update: the source has no parameter '" + item.key() + "'");
    torch::Tensor& t = item.value();
    if (t.sizes() == s->sizes()) {
      t.copy_(*s);
      continue;
    }
    const bool obs_layer = item.key() == "cur_fc.weight" || item.key() == "obs_fc.weight";
    if (!obs_layer || t.dim() != 2 || s->dim() != 2 || t.size(0) != s->size(0) || t.size(1) < s->size(1))
      throw std::invalid_argument("widen_update: parameter '" + item.key() + "' differs in shape beyond extra inputs");
    t.zero_();
    t.narrow(1, 0, s->size(1)).copy_(*s);
  }
}

torch::Tensor to_tensor(const Vec& v, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32).clone();
}

}  // namespace tgrl
