#include "core/linear_analysis.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stickslip {

Eigen::Matrix3d closedLoopMatrix(const Parameters& p, bool includeViscous) {
    const double Kd = p.Kd + (includeViscous ? p.b : 0.0);
    Eigen::Matrix3d A;  // eq. (2), state (y, x, v)
    A << 0, 1, 0,
         0, 0, 1,
         -p.integralGain() / p.m, -p.Kp / p.m, -Kd / p.m;
    return A;
}

LinearAnalysis analyseLinear(const Parameters& p, bool includeViscous) {
    LinearAnalysis r;
    const Eigen::Matrix3d A = closedLoopMatrix(p, includeViscous);
    const double Kd = p.Kd + (includeViscous ? p.b : 0.0);
    const char* kd = includeViscous ? "(K_d + b)" : "K_d";
    char line[256];
    if (p.control == Control::PID) {
        Eigen::EigenSolver<Eigen::Matrix3d> solver(A, false);
        for (int i = 0; i < 3; ++i) r.eigenvalues.push_back(solver.eigenvalues()[i]);
        // Routh–Hurwitz for m s^3 + K_d s^2 + K_p s + K_i: all coefficients > 0 and K_d K_p > m K_i.
        const double lhs = Kd * p.Kp, rhs = p.m * p.Ki;
        r.routhHurwitzMargin = lhs - rhs;
        const double tol = 1e-12 * std::max({std::abs(lhs), std::abs(rhs), 1e-300});
        if (p.Ki == 0) {
            // s (m s^2 + K_d s + K_p): a simple root at 0 (marginal) unless K_p = 0 makes it
            // double, and x then grows linearly (unstable).
            r.stability = p.Kp > 0 ? Stability::Marginal : Stability::Unstable;
        } else if (p.Kp > 0 && Kd > 0 && std::abs(lhs - rhs) <= tol) {
            r.stability = Stability::Marginal;  // a simple pair on the imaginary axis
        } else if (p.Kp > 0 && Kd > 0 && lhs > rhs) {
            r.stability = Stability::Stable;
        } else {
            r.stability = Stability::Unstable;
        }
        const char* relation = r.stability == Stability::Stable ? ">"
                               : r.stability == Stability::Marginal ? "=" : "<";
        if (p.Ki == 0 && p.Kp > 0)
            std::snprintf(line, sizeof line, "marginal: K_i = 0 puts an eigenvalue at s = 0");
        else if (p.Ki == 0)
            std::snprintf(line, sizeof line,
                          "unstable: K_i = K_p = 0 put a double eigenvalue at s = 0");
        else
            std::snprintf(line, sizeof line, "%s: %s K_p = %.4g %s m K_i = %.4g",
                          std::string(name(r.stability)).c_str(), kd, lhs, relation, rhs);
    } else {
        Eigen::EigenSolver<Eigen::Matrix2d> solver(A.bottomRightCorner<2, 2>(), false);
        for (int i = 0; i < 2; ++i) r.eigenvalues.push_back(solver.eigenvalues()[i]);
        r.routhHurwitzMargin = std::min(p.Kp, Kd);
        // m s^2 + K_d s + K_p: stable with both > 0; one of them 0 puts a simple root (s = 0, or
        // a pair ±i sqrt(K_p/m)) on the axis; both 0 a double root at 0, where x grows as v0 t.
        if (p.Kp > 0 && Kd > 0) r.stability = Stability::Stable;
        else if (p.Kp > 0 || Kd > 0) r.stability = Stability::Marginal;
        else r.stability = Stability::Unstable;
        std::snprintf(line, sizeof line, "%s: PD loop m s^2 + %s s + K_p with %s = %.4g, K_p = %.4g",
                      std::string(name(r.stability)).c_str(), kd, kd, Kd, p.Kp);
    }
    std::sort(r.eigenvalues.begin(), r.eigenvalues.end(),
              [](const std::complex<double>& a, const std::complex<double>& b) {
                  return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
              });
    r.verdict = line;
    return r;
}

std::string_view name(Stability s) {
    switch (s) {
    case Stability::Stable: return "stable";
    case Stability::Marginal: return "marginal";
    case Stability::Unstable: return "unstable";
    }
    return "";
}

}  // namespace stickslip
