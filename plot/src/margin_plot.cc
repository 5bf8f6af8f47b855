#include "actpoly/plot/margin_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "canvas.h"

namespace actpoly {
namespace {

using internal::Elided;
using internal::Text;

void Check(const MarginPlot& plot) {
  if (plot.t.empty()) throw std::invalid_argument("the margin plot has no samples");
  if (plot.margin.size() != plot.t.size()) throw std::invalid_argument("the margin plot needs a margin per sample");
  if (plot.in_contact.size() != plot.legs.size()) throw std::invalid_argument("the gait diagram needs a row per leg");
  for (const std::vector<bool>& row : plot.in_contact) {
    if (row.size() != plot.t.size()) throw std::invalid_argument("the gait diagram needs a cell per sample");
  }
  for (std::size_t k = 1; k < plot.t.size(); ++k) {
    if (!(plot.t[k] > plot.t[k - 1])) throw std::invalid_argument("the margin plot's times must increase");
  }
}

void Draw(cairo_t* cr, const MarginPlot& plot) {
  const double W = plot.width, H = plot.height;
  const double left = 80, right = W - 30, top = 60;
  const double gait_row = 18, gait_height = gait_row * static_cast<double>(plot.legs.size());
  const double bottom = H - 70 - gait_height - (plot.legs.empty() ? 0 : 20);
  const double t0 = plot.t.front(), t1 = plot.t.size() > 1 ? plot.t.back() : plot.t.front() + 1.0;
  double lo = 0.0, hi = 0.0;
  for (const double m : plot.margin) {
    if (std::isfinite(m)) lo = std::min(lo, m), hi = std::max(hi, m);
  }
  if (hi - lo < 1e-9) hi = lo + 1.0;
  const double pad = 0.08 * (hi - lo);
  lo -= pad, hi += pad;
  const auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * (right - left); };
  const auto Y = [&](double m) { return bottom - (m - lo) / (hi - lo) * (bottom - top); };
  Text(cr, W / 2, 35, plot.title, 18, 0.5);
  // Infeasible intervals, shaded to half a sample either side.
  const double half = 0.5 * (t1 - t0) / std::max<double>(1.0, static_cast<double>(plot.t.size() - 1));
  for (const auto& [interval, label] : plot.infeasible) {
    const double a = X(std::max(t0, interval.first - half)), b = X(std::min(t1, interval.second + half));
    cairo_set_source_rgba(cr, 0.9, 0.15, 0.1, 0.25);
    cairo_rectangle(cr, a, top, b - a, bottom - top);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.6, 0.05, 0.05);
    Text(cr, a + 4, top + 16, Elided(cr, label, 12, right - a - 8), 12);
  }
  // Frame, zero line, ticks.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
  cairo_move_to(cr, left, Y(0.0)), cairo_line_to(cr, right, Y(0.0));
  cairo_stroke(cr);
  // Ticks at round values (1, 2 or 5 × 10^k), about five per axis.
  char label[32], format[16];
  const double m_step = internal::NiceStep(hi - lo, 5, format);
  for (double m = std::ceil(lo / m_step) * m_step; m <= hi; m += m_step) {
    std::snprintf(label, sizeof label, format, std::abs(m) < 1e-9 * m_step ? 0.0 : m);
    Text(cr, left - 8, Y(m) + 4, label, 12, 1.0);
  }
  const double t_step = internal::NiceStep(t1 - t0, 5, format);
  for (double t = std::ceil(t0 / t_step - 1e-9) * t_step; t <= t1 + 1e-9 * t_step; t += t_step) {
    std::snprintf(label, sizeof label, format, std::abs(t) < 1e-9 * t_step ? 0.0 : t);
    Text(cr, X(t), H - 50, label, 12, 0.5);
  }
  Text(cr, (left + right) / 2, H - 28, "t [s]", 14, 0.5);
  cairo_save(cr);
  cairo_translate(cr, left - 52, (top + bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, "margin [N]", 14, 0.5);
  cairo_restore(cr);
  // The margin, broken where it has no value.
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
  cairo_set_line_width(cr, 2.0);
  bool drawing = false;
  for (std::size_t k = 0; k < plot.t.size(); ++k) {
    if (!std::isfinite(plot.margin[k])) {
      drawing = false;
      continue;
    }
    (drawing ? cairo_line_to : cairo_move_to)(cr, X(plot.t[k]), Y(plot.margin[k]));
    drawing = true;
  }
  cairo_stroke(cr);
  // The gait diagram: a dark bar per leg where its foot is down.
  const double gait_top = bottom + 20;
  for (std::size_t l = 0; l < plot.legs.size(); ++l) {
    const double y = gait_top + gait_row * static_cast<double>(l);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(cr, left - 8, y + gait_row - 5, plot.legs[l], 12, 1.0);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    for (std::size_t k = 0; k < plot.t.size(); ++k) {
      if (!plot.in_contact[l][k]) continue;
      const double a = X(std::max(t0, plot.t[k] - half)), b = X(std::min(t1, plot.t[k] + half));
      cairo_rectangle(cr, a, y + 3, b - a, gait_row - 6);
    }
    cairo_fill(cr);
  }
}

}  // namespace

void DrawMarginPlot(const MarginPlot& plot, const std::string& path) {
  Check(plot);
  internal::WriteFigure(path, plot.width, plot.height, [&plot](cairo_t* cr) { Draw(cr, plot); });
}

}  // namespace actpoly
