#include "core/step_limits.h"

#include "core/friction.h"
#include "core/linear_analysis.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

namespace stickslip {
namespace {

double rk4Amplification(std::complex<double> z) {
    return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

// The first s > 0 where |R(s λ)| exceeds 1 along the ray s λ (RK4's region reaches |z| < 2.83).
double rayLimit(std::complex<double> lambda) {
    const double r = std::abs(lambda);
    if (r == 0.0 || lambda.real() > 0) return std::numeric_limits<double>::infinity();
    const auto unstable = [&](double s) { return rk4Amplification(s * lambda) > 1.0 + 1e-12; };
    constexpr int kScan = 400;
    const double sMax = 3.0 / r;
    double lo = 0.0;
    for (int k = 1; k <= kScan; ++k) {
        const double s = sMax * k / kScan;
        if (unstable(s)) {
            double hi = s;
            for (int i = 0; i < 80; ++i) {
                const double mid = 0.5 * (lo + hi);
                (unstable(mid) ? hi : lo) = mid;
            }
            return lo;
        }
        lo = s;
    }
    return sMax;
}

}  // namespace

double rk4StableStep(const Parameters& p) {
    const Eigen::Matrix3d A = closedLoopMatrix(p, true);
    Eigen::EigenSolver<Eigen::Matrix3d> solver(A, false);
    double h = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) h = std::min(h, rayLimit(solver.eigenvalues()[i]));
    return h;
}

double bandJumpRatio(const Parameters& p, double step) {
    const double a = (p.Fs + slipForcePositive(p, p.alpha)) / p.m;
    return a * step / (2.0 * p.alpha);
}

double bandResolvingStep(const Parameters& p) {
    return 2.0 * p.alpha * p.m / (p.Fs + slipForcePositive(p, p.alpha));
}

std::vector<std::string> stepWarnings(const Parameters& p, const SimulationOptions& o) {
    std::vector<std::string> out;
    if (p.formulation != Formulation::KarnoppBand ||
        resolveIntegrator(p, o.integrator) != Integrator::RK4)
        return out;
    const double ratio = bandJumpRatio(p, o.step);
    if (ratio > kBandJumpRatio) {
        char line[320];
        std::snprintf(line, sizeof line,
                      "the RK4 step %.3g s is too large to resolve the Karnopp band alpha = %.3g m/s "
                      "(one step changes v by up to %.3g band widths): expect spurious reversals "
                      "and step noise; use step <= %.2g s or integrator dopri5",
                      o.step, p.alpha, ratio, bandResolvingStep(p));
        out.emplace_back(line);
    }
    return out;
}

}  // namespace stickslip
