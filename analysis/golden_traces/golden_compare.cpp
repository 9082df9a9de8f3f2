#include "golden_compare.hpp"

#include <cmath>

#include "puma560/output/number_format.hpp"

namespace puma::golden {

SetComparison compare_set(const GoldenSet& golden, const SetTolerances& tol,
                          const ToleranceRule& rule, const GoldenSet& fresh) {
  SetComparison c;
  c.name = golden.name;
  c.golden_status = golden.status;
  c.fresh_status = fresh.status;
  c.golden_rows = golden.rows.size();
  c.fresh_rows = fresh.rows.size();
  c.end_time_tolerance_s = tol.end_time_tolerance_s;
  c.end_time_deviation_s = std::abs(fresh.end_time_s - golden.end_time_s);
  if (fresh.signals != golden.signals) {
    c.problems.emplace_back("the fresh run has other signals than the golden file");
    return c;
  }
  if (fresh.status != golden.status)
    c.problems.push_back("status " + fresh.status + ", golden " + golden.status);
  if (!(c.end_time_deviation_s <= c.end_time_tolerance_s))
    c.problems.push_back("end time " + significant(fresh.end_time_s, 6) + " s, golden " +
                         significant(golden.end_time_s, 6) + " s (tolerance " +
                         significant(c.end_time_tolerance_s, 6) + " s)");
  // A trace that ends within the end-time tolerance may have a row more or less.
  const double period =
      is_trace(golden) && golden.rows.size() > 1 ? golden.rows[1][0] - golden.rows[0][0] : 0;
  const std::size_t allowed =
      is_trace(golden) ? static_cast<std::size_t>(std::ceil(c.end_time_tolerance_s / period)) + 1
                       : 0;
  const std::size_t diff =
      c.fresh_rows > c.golden_rows ? c.fresh_rows - c.golden_rows : c.golden_rows - c.fresh_rows;
  if (diff > allowed)
    c.problems.push_back(std::to_string(c.fresh_rows) + " rows, golden " +
                         std::to_string(c.golden_rows));
  c.compared_rows = std::min(c.fresh_rows, c.golden_rows);
  for (std::size_t k = 0; k < golden.signals.size(); ++k) {
    SignalDeviation d;
    d.signal = golden.signals[k];
    d.tolerance = tolerance_at(tol, golden, d.signal, 0, rule);
    for (std::size_t r = 0; r < c.compared_rows; ++r) {
      const double dev = std::abs(fresh.rows[r][k] - golden.rows[r][k]);
      const double t = tolerance_at(tol, golden, d.signal, r, rule);
      const double ratio = std::isnan(dev) ? INFINITY : dev / t;
      d.max_abs_deviation = std::max(d.max_abs_deviation, std::isnan(dev) ? INFINITY : dev);
      if (r == 0 || ratio > d.worst_ratio) {
        d.worst_ratio = ratio;
        d.deviation_at_worst = dev;
        d.tolerance = t;
        d.at = is_trace(golden) ? golden.rows[r][0] : static_cast<double>(r);
      }
    }
    if (d.worst_ratio > 1)
      c.problems.push_back(d.signal +
                           ": |fresh - golden| = " + significant(d.deviation_at_worst, 6) +
                           " > tolerance " + significant(d.tolerance, 6) +
                           (is_trace(golden) ? " at t = " : " at row ") + significant(d.at, 6));
    c.signals.push_back(d);
  }
  c.pass = c.problems.empty();
  return c;
}

}  // namespace puma::golden
