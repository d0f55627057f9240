// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SensitivityReport.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <vector>

namespace vservo {

CsvColumns sensitivity_columns()
{
  return {{"marker", "", "the marker"},
          {"factor", "", "the factor varied, its name carrying its unit (distance_m, tilt_x_deg, gain, ...)"},
          {"value", "factor's", "the factor's value, in the unit its name gives"},
          {"samples", "", "jittered samples rendered at this value"},
          {"success_rate", "fraction", "samples found with every point within --tolerance, over samples"},
          {"median_err_px", "px", "median point error over the points of the samples found (empty when none)"},
          {"p95_err_px", "px", "95th percentile of the same"},
          {"median_ms", "ms", "median detection time (full-frame mode)"}};
}

std::string sensitivity_header() { return csv_header(sensitivity_columns()); }

namespace {

std::string number(double v, const char *format = "%g")
{
  if (!std::isfinite(v))
    throw std::runtime_error("the sensitivity study computed a value that is not finite; nothing was written");
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string cell(const std::optional<double> &v) { return v ? number(*v, "%.4g") : ""; }

}  // namespace

void write_sensitivity_csv(std::ostream &out, const std::vector<SensitivityRow> &rows)
{
  out << sensitivity_header() << '\n';
  for (const SensitivityRow &r : rows)
    out << r.marker << ',' << r.factor << ',' << number(r.value) << ',' << r.samples << ','
        << (r.samples ? number(r.success_rate, "%.4g") : "") << ',' << cell(r.median_err_px) << ','
        << cell(r.p95_err_px) << ',' << cell(r.median_ms) << '\n';
}

StopsWorkingAt stops_working_at(const SensitivityFactor &factor, const std::vector<SensitivityRow> &rows,
                                const std::string &marker, double threshold)
{
  std::map<double, const SensitivityRow *> by_value;
  for (const SensitivityRow &r : rows)
    if (r.marker == marker && r.factor == factor.name)
      by_value[r.value] = &r;
  const auto fails = [&](double value) {
    const auto it = by_value.find(value);
    return it != by_value.end() && it->second->samples > 0 && it->second->success_rate < threshold;
  };
  StopsWorkingAt result;
  if (std::find(factor.values.begin(), factor.values.end(), factor.nominal) == factor.values.end())
    throw std::logic_error("sensitivity factor " + factor.name + " does not sweep its nominal value");
  result.fails_at_nominal = fails(factor.nominal);
  // Each side walked outward from the nominal by value, whatever order the values were given
  // in (jpeg_quality's sweep runs down; --values may come in any order).
  std::vector<double> below, above;
  for (const double value : factor.values)
    (value < factor.nominal ? below : above).push_back(value);
  above.erase(std::remove(above.begin(), above.end(), factor.nominal), above.end());
  std::sort(below.begin(), below.end(), std::greater<double>());
  std::sort(above.begin(), above.end());
  result.has_below = !below.empty();
  result.has_above = !above.empty();
  for (const std::vector<double> *side : {&below, &above})
    for (const double value : *side)
      if (fails(value)) {
        (side == &below ? result.below : result.above) = value;
        break;
      }
  return result;
}

void write_stops_working_markdown(std::ostream &out, const std::vector<SensitivityFactor> &factors,
                                  const std::vector<std::string> &markers, const std::vector<SensitivityRow> &rows,
                                  double threshold)
{
  out << "| factor (swept range, nominal) |";
  for (const std::string &m : markers)
    out << ' ' << m << " |";
  out << "\n|---|";
  for (std::size_t k = 0; k < markers.size(); ++k)
    out << "---|";
  out << '\n';
  for (const SensitivityFactor &f : factors) {
    const auto [low, high] = std::minmax_element(f.values.begin(), f.values.end());
    out << "| " << f.name << " (" << number(*low) << "–" << number(*high) << ", " << number(f.nominal) << ") |";
    for (const std::string &m : markers) {
      const StopsWorkingAt s = stops_working_at(f, rows, m, threshold);
      std::string text;
      if (s.fails_at_nominal)
        text = "fails at nominal";
      else if (s.has_below && s.has_above)
        text = (s.below ? "≤ " + number(*s.below) : "—") + " / " + (s.above ? "≥ " + number(*s.above) : "—");
      else if (s.below || s.above)
        text = number(s.below ? *s.below : *s.above);
      else
        text = "—";
      out << ' ' << text << " |";
    }
    out << '\n';
  }
}

std::vector<OutputKind> sensitivity_output_kinds()
{
  return {csv_kind("sensitivity.csv", "marker,factor,value"),
          {"stops_working_at.md", text_starting("| factor"), "a Markdown table starting '| factor'"},
          image_kind("*.png")};
}

}  // namespace vservo
