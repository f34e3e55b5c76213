#pragma once
/// Distribution functions the race tests need (design-methods.md §2.5), computed with Boost.Math;
/// they never throw: a bad argument gives NaN.

namespace automode {

/// P(X > x) for X ~ χ² with `df` degrees of freedom (R: pchisq(x, df, lower.tail = FALSE)).
double chi_squared_survival(double x, double df);

/// The p-quantile of Student's t with `df` degrees of freedom (R: qt(p, df)).
double student_t_quantile(double p, double df);

/// P(Z ≤ z) for Z ~ N(0, 1) (R: pnorm(z)).
double normal_cdf(double z);

/// P(Z > z) for Z ~ N(0, 1), accurate in the far upper tail (R: pnorm(z, lower.tail = FALSE)).
double normal_survival(double z);

/// The p-quantile of N(0, 1) (R: qnorm(p)).
double normal_quantile(double p);

}  // namespace automode
