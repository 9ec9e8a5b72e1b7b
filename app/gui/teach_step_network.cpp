// Step 3, Network: what the loaded model computes from the six sliders.
//   RBN1 / RBN2: the normalized Gaussian basis along one slider and over two, the
//   activations at the sliders, the weight matrix with cond(A), and sigma tried live
//   against the leave-one-out error curve with the paper's min/max distance range.
//   additive: the degree curves per emotion and the gated mixture correction.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "gui/teach_charts.h"
#include "gui/teach_view.h"
#include "mien/model_additive.h"
#include "mien/model_rbf.h"
#include "mien/rbf.h"
#include "mien/sigma_selection.h"

namespace mien::gui {
namespace {

using teach::Axes;
using teach::format;

const ImU32 kText = IM_COL32(220, 220, 225, 255);
const ImU32 kTitle = IM_COL32(255, 255, 255, 255);

std::string short_label(const std::string& label) {
  auto cut = label.find(" [");
  if (cut == std::string::npos) cut = label.find(" (");
  return cut == std::string::npos ? label : label.substr(0, cut);
}

/// The emotion a centre belongs to (its largest component), -1 for the neutral centre.
int centre_emotion(const Eigen::MatrixXd& centres, Eigen::Index j) {
  Eigen::Index best = 0;
  const double v = centres.row(j).maxCoeff(&best);
  return v > 0 ? static_cast<int>(best) : -1;
}

ImU32 centre_colour(int emotion, int alpha = 255) {
  return emotion < 0 ? IM_COL32(200, 200, 200, alpha) : teach::emotion_colour(static_cast<std::size_t>(emotion), alpha);
}

/// A chart's title line above its plot box.
void title(ImDrawList* draw, ImVec2 at, float w, const std::string& t) {
  teach::label(draw, at, ImVec2(w, ImGui::GetTextLineHeight() + 2), t, kTitle);
}

/// The plot box inside a cell: room for a title above, ticks and an axis title below,
/// y ticks to the left.
Axes plot_box(ImVec2 min, ImVec2 size, float tick_w) {
  const float lh = ImGui::GetTextLineHeight();
  Axes a;
  a.min = ImVec2(min.x + tick_w + 6, min.y + 2 * lh + 10);
  a.max = ImVec2(min.x + size.x - 10, min.y + size.y - 2 * lh - 10);
  return a;
}

/// What step 3 needs of an RBF model, computed once per model (and per sigma tried).
struct RbfFacts {
  const RbfModel* model = nullptr;
  Eigen::MatrixXd targets;   // network outputs at the centres (= the training targets)
  SigmaSearch search;
  std::string search_error;
  double sigma = 0;
  RbfNetwork network;        // trained at `sigma`
  double condition = 0;
  std::string train_error;
};

RbfFacts& facts_for(const RbfModel& model, double sigma) {
  static RbfFacts f;
  if (f.model != &model) {
    f = RbfFacts{};
    f.model = &model;
    const RbfNetwork& net = model.network();
    f.targets.resize(net.centre_count(), net.output_size());
    for (Eigen::Index i = 0; i < net.centre_count(); ++i) f.targets.row(i) = net.evaluate(net.centres().row(i).transpose()).transpose();
    try {
      f.search = choose_sigma_loo(net.centres(), f.targets, 25);
    } catch (const std::exception& e) {
      f.search_error = e.what();
    }
  }
  if (f.sigma != sigma) {
    f.sigma = sigma;
    f.train_error.clear();
    try {
      TrainReport report;
      f.network = sigma == model.sigma() ? model.network() : RbfNetwork::train(model.network().centres(), f.targets, sigma, &report);
      f.condition = condition_number_2norm(
          normalized_gaussian_matrix(f.network.centres(), f.network.centres(), f.network.sigmas()));
    } catch (const std::exception& e) {
      f.train_error = e.what();
      f.network = model.network();
    }
  }
  return f;
}

}  // namespace

void TeachView::draw_network(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  if (dynamic_cast<const RbfModel*>(in.model)) return draw_network_rbf(in, min, size);
  if (dynamic_cast<const AdditiveModel*>(in.model)) return draw_network_additive(in, min, size);
  teach::tag(ImGui::GetWindowDrawList(), min, "No teaching figure for a model of kind " + in.model->kind(),
             IM_COL32(255, 200, 120, 255));
}

void TeachView::draw_network_rbf(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const auto& model = dynamic_cast<const RbfModel&>(*in.model);
  const double sigma = settings.sigma > 0 ? settings.sigma : model.sigma();
  RbfFacts& f = facts_for(model, sigma);
  const RbfNetwork& net = f.network;
  const Eigen::MatrixXd& centres = net.centres();
  const Eigen::Index m = net.centre_count();
  const float lh = ImGui::GetTextLineHeight();
  const int sa = std::clamp(settings.slice_a, 0, 5), sb = std::clamp(settings.slice_b, 0, 5);
  const std::string name_a(kEmotionNames[static_cast<std::size_t>(sa)]), name_b(kEmotionNames[static_cast<std::size_t>(sb)]);
  Eigen::VectorXd x(6);
  for (int i = 0; i < 6; ++i) x(i) = in.emotion[static_cast<std::size_t>(i)];

  const float gap = 14;
  // Six charts in a small window (640x400: cells of about 110 x 90 px) overlap their own
  // ticks and labels: the basis along the slider takes the whole figure instead.
  const bool compact = size.y * 0.5f < 8 * lh + 20 || (size.x - 2 * gap) / 3 < 160;
  figure_compact_ = compact;
  const float top_h = compact ? size.y - lh - 6 : size.y * 0.5f;
  const float cw = compact ? size.x : (size.x - 2 * gap) / 3;
  const float tick_w = ImGui::CalcTextSize("0.00").x + 6;

  // (a) the basis along slider a.
  {
    const ImVec2 cmin = min, csize(cw, top_h);
    Axes ax = plot_box(cmin, csize, tick_w);
    ax.x0 = 0, ax.x1 = 1.2, ax.y0 = 0, ax.y1 = 1;
    title(draw, cmin, cw, "basis g_j(x) along " + name_a);
    teach::draw_axes(draw, ax, 4, 4, "%.1f", "%.2f", name_a + " (others as set)", "");
    draw->PushClipRect(ax.min, ax.max, true);
    constexpr int kSamples = 72;
    std::vector<Eigen::VectorXd> g(kSamples + 1);
    for (int s = 0; s <= kSamples; ++s) {
      Eigen::VectorXd p = x;
      p(sa) = 1.2 * s / kSamples;
      g[static_cast<std::size_t>(s)] = net.basis(p);
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const int e = centre_emotion(centres, j);
      const bool on_axis = e == sa || e < 0;
      std::vector<ImVec2> line;
      for (int s = 0; s <= kSamples; ++s) line.push_back(ax.at(1.2 * s / kSamples, g[static_cast<std::size_t>(s)](j)));
      draw->AddPolyline(line.data(), static_cast<int>(line.size()), centre_colour(e, on_axis ? 255 : 90), 0, on_axis ? 2.0f : 1.0f);
    }
    const ImVec2 now = ax.at(x(sa), 0);
    draw->AddLine(ImVec2(now.x, ax.min.y), ImVec2(now.x, ax.max.y), IM_COL32(255, 255, 255, 160), 1.5f);
    draw->PopClipRect();
  }
  if (compact) {
    draw->AddText(ImVec2(min.x, min.y + size.y - lh), kText, "A larger window shows five more charts.");
    return;
  }

  // (b) sum of Gaussians over sliders a x b, centres marked.
  {
    const ImVec2 cmin(min.x + cw + gap, min.y), csize(cw, top_h);
    Axes ax = plot_box(cmin, csize, tick_w);
    const float side = std::min(ax.max.x - ax.min.x, ax.max.y - ax.min.y);
    ax.max = ImVec2(ax.min.x + side, ax.min.y + side);
    ax.x0 = 0, ax.x1 = 1.2, ax.y0 = 0, ax.y1 = 1.2;
    title(draw, cmin, cw, format("sum of Gaussians, sigma %.3g", sigma));
    constexpr int kCells = 40;
    std::vector<double> heat(kCells * kCells);
    double top = 1e-300;
    const double inv = 1.0 / (2 * sigma * sigma);
    for (int iy = 0; iy < kCells; ++iy)
      for (int ix = 0; ix < kCells; ++ix) {
        Eigen::VectorXd p = x;
        p(sa) = 1.2 * (ix + 0.5) / kCells;
        p(sb) = 1.2 * (iy + 0.5) / kCells;
        double sum = 0;
        for (Eigen::Index j = 0; j < m; ++j) sum += std::exp(-(p - centres.row(j).transpose()).squaredNorm() * inv);
        heat[static_cast<std::size_t>(iy * kCells + ix)] = sum;
        top = std::max(top, sum);
      }
    for (int iy = 0; iy < kCells; ++iy)
      for (int ix = 0; ix < kCells; ++ix)
        draw->AddRectFilled(ax.at(1.2 * ix / kCells, 1.2 * (iy + 1) / kCells), ax.at(1.2 * (ix + 1) / kCells, 1.2 * iy / kCells),
                            teach::sequential(heat[static_cast<std::size_t>(iy * kCells + ix)] / top));
    teach::draw_axes(draw, ax, 4, 4, "%.1f", "%.1f", name_a, name_b, false);
    // Centres: filled when they lie in this slice (their other sliders equal the current ones).
    for (Eigen::Index j = 0; j < m; ++j) {
      double off = 0;
      for (int k = 0; k < 6; ++k)
        if (k != sa && k != sb) off += std::abs(centres(j, k) - x(k));
      const ImVec2 c = ax.at(centres(j, sa), centres(j, sb));
      const int e = centre_emotion(centres, j);
      if (off < 1e-9) draw->AddCircleFilled(c, 4.5f, centre_colour(e)), draw->AddCircle(c, 4.5f, IM_COL32(0, 0, 0, 255));
      else draw->AddCircle(c, 3.0f, IM_COL32(255, 255, 255, 70));
    }
    const ImVec2 now = ax.at(x(sa), x(sb));
    draw->AddLine(ImVec2(now.x - 7, now.y), ImVec2(now.x + 7, now.y), IM_COL32(255, 255, 255, 255), 2.0f);
    draw->AddLine(ImVec2(now.x, now.y - 7), ImVec2(now.x, now.y + 7), IM_COL32(255, 255, 255, 255), 2.0f);
  }

  // (c) activations at the sliders: the ten largest.
  {
    const ImVec2 cmin(min.x + 2 * (cw + gap), min.y);
    title(draw, cmin, cw, "activations g_j at the sliders");
    const Eigen::VectorXd g = net.basis(x);
    std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return g(a) > g(b); });
    const int shown = static_cast<int>(std::min<Eigen::Index>(m, 10));
    float label_w = 0;
    for (int k = 0; k < shown; ++k)
      label_w = std::max(label_w, ImGui::CalcTextSize(short_label(model.centre_labels()[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]).c_str()).x);
    label_w += 8;
    const float value_w = ImGui::CalcTextSize("0.000").x + 8;
    const float row = std::min(lh + 6, (top_h - 2 * lh - 20) / static_cast<float>(shown + 1));
    float y = cmin.y + lh + 10;
    for (int k = 0; k < shown; ++k) {
      const Eigen::Index j = order[static_cast<std::size_t>(k)];
      const std::string name = short_label(model.centre_labels()[static_cast<std::size_t>(j)]);
      teach::label(draw, ImVec2(cmin.x, y), ImVec2(label_w, row), name, kText);
      const float full = cw - label_w - value_w;
      draw->AddRectFilled(ImVec2(cmin.x + label_w, y + 2), ImVec2(cmin.x + label_w + full, y + row - 2), IM_COL32(50, 50, 58, 255));
      draw->AddRectFilled(ImVec2(cmin.x + label_w, y + 2), ImVec2(cmin.x + label_w + full * static_cast<float>(std::clamp(g(j), 0.0, 1.0)), y + row - 2),
                          centre_colour(centre_emotion(centres, j)));
      teach::label(draw, ImVec2(cmin.x + label_w + full + 4, y), ImVec2(value_w - 4, row), format("%.3f", g(j)), kText, 1.0f);
      y += row;
    }
    const double rest = std::max(0.0, 1.0 - [&] { double s = 0; for (int k = 0; k < shown; ++k) s += g(order[static_cast<std::size_t>(k)]); return s; }());
    if (m > shown)
      teach::label(draw, ImVec2(cmin.x, y), ImVec2(cw, row), format("other %d centres: %.3f (all sum to 1)", static_cast<int>(m - shown), rest), kText);
  }

  // (d) the weights as a heat map, signed log scale.
  const float bottom_y = min.y + top_h + 6;
  const float bottom_h = size.y - top_h - 6;
  {
    const float w = 2 * cw + gap;
    const Eigen::MatrixXd& W = net.weights();
    const double wmax = std::max(1e-12, W.cwiseAbs().maxCoeff());
    title(draw, ImVec2(min.x, bottom_y),
          w, format("weights W: %d centres x %d outputs (standardized), |w| up to %.2g;  cond(A) = %.3g", static_cast<int>(m),
                    static_cast<int>(W.cols()), wmax, f.condition));
    // Row labels: one per emotion group of centres.
    float label_w = 0;
    for (std::size_t e = 0; e < kEmotionCount; ++e) label_w = std::max(label_w, ImGui::CalcTextSize(std::string(kEmotionNames[e]).c_str()).x);
    label_w = std::max(label_w, ImGui::CalcTextSize("neutral").x) + 8;
    const ImVec2 hm_min(min.x + label_w, bottom_y + lh + 10);
    const std::string key_top = format("+%.0e", wmax), key_bottom = format("-%.0e", wmax);
    const float key_text_w = std::max(ImGui::CalcTextSize(key_top.c_str()).x, ImGui::CalcTextSize(key_bottom.c_str()).x) + 6;
    const ImVec2 hm_max(min.x + w - key_text_w - 30, bottom_y + bottom_h - lh - 12);
    const float cell_w = (hm_max.x - hm_min.x) / static_cast<float>(W.cols());
    const float cell_h = (hm_max.y - hm_min.y) / static_cast<float>(m);
    const double log_top = std::log10(1 + wmax);
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index k = 0; k < W.cols(); ++k) {
        const double v = W(j, k);
        const double s = (v < 0 ? -1 : 1) * std::log10(1 + std::abs(v)) / log_top;
        const ImVec2 a(hm_min.x + cell_w * static_cast<float>(k), hm_min.y + cell_h * static_cast<float>(j));
        draw->AddRectFilled(a, ImVec2(a.x + cell_w + 0.5f, a.y + cell_h + 0.5f), teach::diverging(s));
      }
    draw->AddRect(hm_min, hm_max, IM_COL32(200, 200, 200, 120));
    Eigen::Index start = 0;
    while (start < m) {
      const int e = centre_emotion(centres, start);
      Eigen::Index end = start + 1;
      while (end < m && centre_emotion(centres, end) == e) ++end;
      const float y0 = hm_min.y + cell_h * static_cast<float>(start), y1 = hm_min.y + cell_h * static_cast<float>(end);
      const std::string name = e < 0 ? "neutral" : std::string(kEmotionNames[static_cast<std::size_t>(e)]);
      if (y1 - y0 >= lh * 0.9f || m <= 8) teach::label(draw, ImVec2(min.x, (y0 + y1) / 2 - lh / 2), ImVec2(label_w - 6, lh), name, centre_colour(e), 1.0f);
      if (start > 0) draw->AddLine(ImVec2(hm_min.x, y0), ImVec2(hm_max.x, y0), IM_COL32(0, 0, 0, 255));
      start = end;
    }
    // Columns grouped by the points' groups (x and y of each point).
    const Schema& schema = *in.schema;
    std::size_t p = 0;
    while (p < schema.size()) {
      const std::string& g = schema.point(p).group;
      std::size_t q = p;
      while (q < schema.size() && schema.point(q).group == g) ++q;
      const float x0 = hm_min.x + cell_w * static_cast<float>(2 * p), x1 = hm_min.x + cell_w * static_cast<float>(2 * q);
      teach::label(draw, ImVec2(x0, hm_max.y + 2), ImVec2(x1 - x0, lh + 2), format("%s %zu-%zu", g.c_str(), p, q - 1), kText, 0.5f);
      if (p > 0) draw->AddLine(ImVec2(x0, hm_min.y), ImVec2(x0, hm_max.y), IM_COL32(0, 0, 0, 255));
      p = q;
    }
    // Colour key.
    const ImVec2 key_min(hm_max.x + 14, hm_min.y), key_max(hm_max.x + 26, hm_max.y);
    for (int s = 0; s < 32; ++s) {
      const float fs = static_cast<float>(s);
      const float y0 = key_min.y + (key_max.y - key_min.y) * fs / 32.0f, y1 = key_min.y + (key_max.y - key_min.y) * (fs + 1) / 32.0f;
      draw->AddRectFilled(ImVec2(key_min.x, y0), ImVec2(key_max.x, y1 + 0.5f), teach::diverging(1.0 - 2.0 * (s + 0.5) / 32.0));
    }
    teach::label(draw, ImVec2(key_max.x + 2, key_min.y - lh / 2), ImVec2(key_text_w, lh), key_top, kText);
    teach::label(draw, ImVec2(key_max.x + 2, (key_min.y + key_max.y) / 2 - lh / 2), ImVec2(key_text_w, lh), "0", kText);
    teach::label(draw, ImVec2(key_max.x + 2, key_max.y - lh / 2), ImVec2(key_text_w, lh), key_bottom, kText);
  }

  // (e) leave-one-out error against sigma, the paper's range and the sigma tried.
  {
    const ImVec2 cmin(min.x + 2 * (cw + gap), bottom_y), csize(cw, bottom_h);
    title(draw, cmin, cw, "leave-one-out RMS error (standardized) vs sigma");
    if (!f.search_error.empty() || f.search.table.empty()) {
      teach::tag(draw, ImVec2(cmin.x, cmin.y + lh + 10), "no LOO table: " + f.search_error, IM_COL32(255, 200, 120, 255));
    } else {
      const SigmaSearch& s = f.search;
      Axes ax = plot_box(cmin, csize, ImGui::CalcTextSize("0.0088").x + 6);
      ax.x0 = std::log10(s.min_input_distance / 2), ax.x1 = std::log10(s.max_input_distance * 2);
      double lo = 1e300, hi = 0;
      for (const SigmaScore& r : s.table)
        if (r.usable && std::isfinite(r.loo_rms) && r.loo_rms > 0) lo = std::min(lo, r.loo_rms), hi = std::max(hi, r.loo_rms);
      if (hi <= 0) lo = 1e-3, hi = 1;
      const double span = std::max(0.3, std::log10(hi / lo));
      ax.y0 = std::log10(lo) - 0.12 * span, ax.y1 = std::log10(hi) + 0.12 * span;
      draw->AddRectFilled(ax.min, ax.max, IM_COL32(24, 24, 28, 255));
      draw->AddRectFilled(ImVec2(ax.at(std::log10(s.min_input_distance), 0).x, ax.min.y),
                          ImVec2(ax.at(std::log10(s.max_input_distance), 0).x, ax.max.y), IM_COL32(90, 90, 140, 60));
      teach::Axes ticks = ax;
      teach::draw_axes(draw, ticks, 0, 0, "", "", "", "", false);
      // Log ticks: decades on y, the min/max distance and the sigma tried on x.
      for (int k = 0; k <= 4; ++k) {
        const double e = ax.y0 + (ax.y1 - ax.y0) * k / 4;
        const ImVec2 p = ax.at(ax.x0, e);
        draw->AddLine(ImVec2(ax.min.x, p.y), ImVec2(ax.max.x, p.y), IM_COL32(255, 255, 255, 28));
        const std::string t = format("%.2g", std::pow(10.0, e));
        const float tw = ImGui::CalcTextSize(t.c_str()).x + 4;
        teach::label(draw, ImVec2(ax.min.x - tw - 2, p.y - lh / 2), ImVec2(tw, lh), t, kText, 1.0f);
      }
      std::vector<ImVec2> line;
      for (const SigmaScore& r : s.table)
        if (r.usable && std::isfinite(r.loo_rms) && r.loo_rms > 0) line.push_back(ax.at(std::log10(r.sigma), std::log10(r.loo_rms)));
      draw->PushClipRect(ax.min, ax.max, true);
      draw->AddPolyline(line.data(), static_cast<int>(line.size()), IM_COL32(120, 200, 255, 255), 0, 2.0f);
      for (const ImVec2& p : line) draw->AddCircleFilled(p, 2.5f, IM_COL32(120, 200, 255, 255));
      const auto vline = [&](double sg, ImU32 col) {
        const float px = ax.at(std::log10(sg), 0).x;
        draw->AddLine(ImVec2(px, ax.min.y), ImVec2(px, ax.max.y), col, 2.0f);
      };
      vline(s.best_sigma, IM_COL32(120, 230, 120, 255));
      vline(model.sigma(), IM_COL32(255, 255, 255, 200));
      vline(sigma, IM_COL32(255, 210, 60, 255));
      draw->PopClipRect();
      const float bx = ax.at(std::log10(s.min_input_distance), 0).x, ex = ax.at(std::log10(s.max_input_distance), 0).x;
      teach::label(draw, ImVec2(bx - 30, ax.max.y + 2), ImVec2(60, lh + 2), format("%.2g", s.min_input_distance), kText, 0.5f);
      teach::label(draw, ImVec2(ex - 30, ax.max.y + 2), ImVec2(60, lh + 2), format("%.2g", s.max_input_distance), kText, 0.5f);
      const std::string xt = "sigma; band: the paper's min..max distance";
      teach::label(draw, ImVec2(cmin.x, ax.max.y + lh + 4), ImVec2(cw, lh + 2), xt, kText);
      const std::string key = format("tried %.3g  model %.3g  best %.3g", sigma, model.sigma(), s.best_sigma);
      teach::label(draw, ImVec2(cmin.x, cmin.y + lh + 4), ImVec2(cw, lh + 2), key,
                   IM_COL32(255, 210, 60, 255));
    }
    if (!f.train_error.empty())
      teach::tag(draw, ImVec2(cmin.x, cmin.y + csize.y - lh - 8), "sigma " + format("%.3g", sigma) + ": " + f.train_error,
                 IM_COL32(255, 140, 120, 255));
  }
}

void TeachView::draw_network_additive(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const auto& model = dynamic_cast<const AdditiveModel&>(*in.model);
  const Schema& schema = *in.schema;
  const float lh = ImGui::GetTextLineHeight();
  const float gap = 16;
  // In a small window (640x400 gives cells of about 170 x 90 px) four charts leave no
  // room for their ticks and legends, which then overlap: the degree curves, the step's
  // point, take the whole figure, and a line says where the other three went.
  const bool compact = (size.y - gap) / 2 < 8 * lh + 20 || (size.x - gap) / 2 < 180;
  figure_compact_ = compact;
  const float cw = compact ? size.x : (size.x - gap) / 2;
  const float ch = compact ? size.y - lh - 6 : (size.y - gap) / 2;
  const float tick_w = ImGui::CalcTextSize("-0.00").x + 6;
  const std::size_t n = model.output_size();
  const auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) s += v[i] * v[i] + v[i + 1] * v[i + 1];
    return std::sqrt(s / static_cast<double>(std::max<std::size_t>(1, v.size() / 2)));
  };

  // (a) each emotion's degree curve, as the mean point move; knots marked.
  double top = 1e-6;
  for (std::size_t e = 0; e < kEmotionCount; ++e)
    for (int s = 0; s <= 24; ++s) top = std::max(top, rms(model.curve_value(e, 1.2 * s / 24)));
  {
    Axes ax = plot_box(min, ImVec2(cw, ch), tick_w);
    ax.x0 = 0, ax.x1 = 1.2, ax.y0 = 0, ax.y1 = top * 1.1;
    title(draw, min, cw, "degree curves f_e(t): RMS point move");
    teach::draw_axes(draw, ax, 4, 4, "%.1f", "%.3f", "slider t (alone)", "");
    for (std::size_t e = 0; e < kEmotionCount; ++e) {
      std::vector<ImVec2> line;
      for (int s = 0; s <= 48; ++s) line.push_back(ax.at(1.2 * s / 48, rms(model.curve_value(e, 1.2 * s / 48))));
      draw->AddPolyline(line.data(), static_cast<int>(line.size()), teach::emotion_colour(e), 0, 2.0f);
      const DegreeCurve& c = model.curve(e);
      for (std::size_t k = 0; k < c.degrees.size(); ++k) draw->AddCircleFilled(ax.at(c.degrees[k], rms(c.values[k])), 3.5f, teach::emotion_colour(e));
      if (in.emotion[e] != 0.0) draw->AddCircle(ax.at(in.emotion[e], rms(model.curve_value(e, in.emotion[e]))), 7.0f, IM_COL32(255, 255, 255, 255), 0, 2.0f);
    }
    // Legend inside the plot, top-left: one name a line while six lines take at most 40% of
    // the plot's height, else (presenter mode's large text, a small window) in rows across
    // it, so it never covers the curves' lower part or runs below the axis.
    const float tag_h = lh + 5;
    const bool stacked = kEmotionCount * tag_h <= 0.4f * (ax.max.y - ax.min.y);
    float lx = ax.min.x + 4, ly = ax.min.y + 4;
    for (std::size_t e = 0; e < kEmotionCount; ++e) {
      const std::string name(kEmotionNames[e]);
      const float w = ImGui::CalcTextSize(name.c_str()).x + 10;
      if (!stacked && lx > ax.min.x + 4 && lx + w > ax.max.x - 4) lx = ax.min.x + 4, ly += tag_h;
      const ImVec2 sz = teach::tag(draw, ImVec2(lx, ly), name, teach::emotion_colour(e));
      if (stacked) ly += sz.y + 1;
      else lx += sz.x + 6;
    }
    teach::tag(draw, ImVec2(ax.max.x - ImGui::CalcTextSize("dots: trained degrees").x - 12, ax.max.y - lh - 8), "dots: trained degrees",
               kText);
  }
  if (compact) {
    draw->AddText(ImVec2(min.x, min.y + size.y - lh), kText,
                  "A larger window shows three more charts.");
    return;
  }

  // (b) one point's vertical move per emotion: signed, so up and down read as such.
  {
    const std::vector<double> d = model.displacement_vector(in.emotion);
    std::size_t point = static_cast<std::size_t>(std::max(0, schema.index_of("mouth.L.corner")));
    double best = 0;
    for (std::size_t i = 0; i < schema.size(); ++i)
      if (std::hypot(d[2 * i], d[2 * i + 1]) > best + 1e-12) best = std::hypot(d[2 * i], d[2 * i + 1]), point = i;
    const ImVec2 cmin(min.x + cw + gap, min.y);
    double lo = 0, hi = 0;
    for (std::size_t e = 0; e < kEmotionCount; ++e)
      for (int s = 0; s <= 24; ++s) {
        const double v = model.curve_value(e, 1.2 * s / 24)[2 * point + 1];
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
    const double pad = std::max(1e-3, (hi - lo) * 0.1);
    Axes ax = plot_box(cmin, ImVec2(cw, ch), tick_w);
    ax.x0 = 0, ax.x1 = 1.2, ax.y0 = lo - pad, ax.y1 = hi + pad;
    title(draw, cmin, cw, format("point %zu %s: y move (base, up +)", point, schema.point(point).name.c_str()));
    teach::draw_axes(draw, ax, 4, 4, "%.1f", "%.3f", "slider t (alone)", "");
    draw->AddLine(ax.at(0, 0), ax.at(1.2, 0), IM_COL32(255, 255, 255, 90));
    for (std::size_t e = 0; e < kEmotionCount; ++e) {
      std::vector<ImVec2> line;
      for (int s = 0; s <= 48; ++s) line.push_back(ax.at(1.2 * s / 48, model.curve_value(e, 1.2 * s / 48)[2 * point + 1]));
      draw->AddPolyline(line.data(), static_cast<int>(line.size()), teach::emotion_colour(e), 0, 2.0f);
    }
  }

  // (c) the gate and the correction along the sliders' direction, s * x for s in [0, 1.2].
  {
    const ImVec2 cmin(min.x, min.y + ch + gap);
    Axes ax = plot_box(cmin, ImVec2(cw, ch), tick_w);
    ax.x0 = 0, ax.x1 = 1.2, ax.y0 = 0, ax.y1 = 1;
    title(draw, cmin, cw, "mixture correction along the sliders (s x)");
    teach::draw_axes(draw, ax, 4, 4, "%.1f", "%.1f", "s (0 neutral, 1 the sliders)", "");
    std::vector<double> gate, corr;
    double gmax = 1e-12, cmax = 1e-12;
    for (int s = 0; s <= 48; ++s) {
      EmotionVector e{};
      for (std::size_t i = 0; i < kEmotionCount; ++i) e[i] = in.emotion[i] * 1.2 * s / 48;
      const std::vector<double> total = model.displacement_vector(e);
      std::vector<double> sum(n, 0.0);
      for (std::size_t i = 0; i < kEmotionCount; ++i) {
        const auto v = model.curve_value(i, e[i]);
        for (std::size_t k = 0; k < n; ++k) sum[k] += v[k];
      }
      for (std::size_t k = 0; k < n; ++k) sum[k] = total[k] - sum[k];
      gate.push_back(mixing_gate(e));
      corr.push_back(rms(sum));
      gmax = std::max(gmax, gate.back());
      cmax = std::max(cmax, corr.back());
    }
    std::vector<ImVec2> gl, cl;
    for (int s = 0; s <= 48; ++s) {
      gl.push_back(ax.at(1.2 * s / 48, gate[static_cast<std::size_t>(s)] / gmax));
      cl.push_back(ax.at(1.2 * s / 48, corr[static_cast<std::size_t>(s)] / cmax));
    }
    draw->AddPolyline(gl.data(), static_cast<int>(gl.size()), IM_COL32(255, 210, 60, 255), 0, 2.0f);
    draw->AddPolyline(cl.data(), static_cast<int>(cl.size()), IM_COL32(120, 200, 255, 255), 0, 2.0f);
    const ImVec2 t1 = teach::tag(draw, ImVec2(ax.min.x + 4, ax.min.y + 4),
                                 format("gate sum x_a^2 x_b^2 (max %.3g)", gmax < 1e-11 ? 0.0 : gmax), IM_COL32(255, 210, 60, 255));
    const ImVec2 t2 = teach::tag(draw, ImVec2(ax.min.x + 4, ax.min.y + 6 + t1.y),
                                 format("correction, RMS (max %.3g base)", cmax < 1e-11 ? 0.0 : cmax), IM_COL32(120, 200, 255, 255));
    // Under the two keys (never over them, whatever the font size), else near the axis.
    if (gmax < 1e-11)
      teach::tag(draw, ImVec2(ax.min.x + 4, std::max(ax.min.y + 8 + t1.y + t2.y, ax.max.y - 2 * lh - 12)),
                 "at most one slider is set: gate and correction are zero", kText);
  }

  // (d) each part's share of the output at the sliders.
  {
    const ImVec2 cmin(min.x + cw + gap, min.y + ch + gap);
    title(draw, cmin, cw, "share of each part in the output");
    const auto parts = model.contributions(in.emotion);
    if (parts.empty()) {
      teach::tag(draw, ImVec2(cmin.x, cmin.y + lh + 12), "all sliders at zero: no parts, no movement", kText);
    } else {
      float label_w = 0;
      for (const auto& [name, v] : parts) label_w = std::max(label_w, ImGui::CalcTextSize(name.c_str()).x);
      label_w += 8;
      const float value_w = ImGui::CalcTextSize("0.000").x + 8;
      const float row = std::min(lh + 8, (ch - lh - 16) / static_cast<float>(parts.size()));
      float y = cmin.y + lh + 12;
      for (const auto& [name, v] : parts) {
        teach::label(draw, ImVec2(cmin.x, y), ImVec2(label_w, row), name, kText);
        const float full = cw - label_w - value_w;
        draw->AddRectFilled(ImVec2(cmin.x + label_w, y + 2), ImVec2(cmin.x + label_w + full, y + row - 2), IM_COL32(50, 50, 58, 255));
        int e = -1;
        for (std::size_t i = 0; i < kEmotionCount; ++i)
          if (name.rfind(std::string(kEmotionNames[i]), 0) == 0) e = static_cast<int>(i);
        draw->AddRectFilled(ImVec2(cmin.x + label_w, y + 2), ImVec2(cmin.x + label_w + full * static_cast<float>(std::clamp(v, 0.0, 1.0)), y + row - 2),
                            e < 0 ? IM_COL32(120, 200, 255, 255) : teach::emotion_colour(static_cast<std::size_t>(e)));
        teach::label(draw, ImVec2(cmin.x + label_w + full + 4, y), ImVec2(value_w - 4, row), format("%.3f", v), kText, 1.0f);
        y += row;
      }
    }
  }
}

}  // namespace mien::gui
