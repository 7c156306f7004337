#include "solver/kernels/kernel_checks.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "solver/error.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/kernels/registry.hpp"

namespace hydro::kernels {
namespace {

/// Surface of the unit sphere in nu dimensions: 2, 2 pi, 4 pi.
constexpr double unit_sphere_surface(int nu) {
  return nu == 1 ? 2.0 : nu == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
}

/// int_a^b of a GSL function by adaptive Gauss-Kronrod (61 points). On a polynomial piece the
/// first rule is exact, so the tolerance only guards against a piece that is not smooth.
double integrate(const gsl_function& function, double a, double b) {
  constexpr std::size_t limit = 200;
  const std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)>
      workspace(gsl_integration_workspace_alloc(limit), &gsl_integration_workspace_free);
  double result = 0, abserr = 0;
  // The programs turn GSL's aborting handler off once in main; the status is checked here.
  const int status = gsl_integration_qag(&function, a, b, 1e-15, 1e-13, limit, GSL_INTEG_GAUSS61,
                                         workspace.get(), &result, &abserr);
  if (status != GSL_SUCCESS)
    throw Error("kernel quadrature on [" + std::to_string(a) + ", " + std::to_string(b) +
                "] failed: " + gsl_strerror(status));
  return result;
}

/// int_a^b f for any callable f(double) -> double.
template <class F>
double integrate(const F& f, double a, double b) {
  gsl_function function;
  function.function = [](double x, void* p) { return (*static_cast<const F*>(p))(x); };
  function.params = const_cast<F*>(&f);  // GSL's void* parameter; f is only read
  return integrate(function, a, b);
}

/// int_0^1 f(q) dq split at the kernel's knots, where w is only piecewise smooth.
template <Kernel K, class F>
double integrate_pieces(const F& f, double scale) {
  double sum = 0, lower = 0;
  for (double knot : K::knots) {
    sum += integrate(f, lower * scale, knot * scale);
    lower = knot;
  }
  return sum + integrate(f, lower * scale, scale);
}

template <Kernel K>
double normalisation(double h) {
  constexpr int nu = K::dimension;
  const double H = K::Gamma * h;
  const auto integrand = [h](double r) {
    return unit_sphere_surface(nu) * std::pow(r, nu - 1) * W<K>(r, h);
  };
  return integrate_pieces<K>(integrand, H);
}

template <Kernel K>
double gamma_quadrature() {
  constexpr int nu = K::dimension;
  const auto moment = [](int k) {
    return integrate_pieces<K>([k](double q) { return std::pow(q, k) * K::w(q); }, 1.0);
  };
  return std::sqrt(nu * moment(nu - 1) / (4 * moment(nu + 1)));
}

/// A deterministic unit vector, well spread over directions as i varies (golden-angle spiral).
template <int Dim>
Vec<Dim> direction(int i, int n) {
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  Vec<Dim> u;
  if constexpr (Dim == 1) {
    u << (i % 2 == 0 ? 1.0 : -1.0);
  } else if constexpr (Dim == 2) {
    u << std::cos(golden * i), std::sin(golden * i);
  } else {
    const double z = 1 - (2 * i + 1.0) / n;
    const double s = std::sqrt(1 - z * z);
    u << s * std::cos(golden * i), s * std::sin(golden * i), z;
  }
  return u;
}

template <Kernel K>
DerivativeErrors derivatives() {
  constexpr int nu = K::dimension;
  constexpr int n = 1000;
  const double h = 0.8;  // any h: the checks are relative
  const double H = K::Gamma * h;
  const double dr = fd_step * H, dh = fd_step * h;
  double scale_r = 0, scale_h = 0;
  double err_r = 0, err_h = 0, err_identity = 0, err_grad = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) / n * H;
    const double exact_r = dW_dr<K>(r, h), exact_h = dW_dh<K>(r, h);
    scale_r = std::max(scale_r, std::abs(exact_r));
    scale_h = std::max(scale_h, std::abs(exact_h));
    const double fd_r = (W<K>(r + dr, h) - W<K>(r - dr, h)) / (2 * dr);
    const double fd_h = (W<K>(r, h + dh) - W<K>(r, h - dh)) / (2 * dh);
    const double identity = -(nu * W<K>(r, h) + r * exact_r) / h;
    err_r = std::max(err_r, std::abs(exact_r - fd_r));
    err_h = std::max(err_h, std::abs(exact_h - fd_h));
    err_identity = std::max(err_identity, std::abs(exact_h - identity));
    const Vec<nu> x = r * direction<nu>(i, n);
    const Vec<nu> grad = grad_W<K>(x, h);
    for (int a = 0; a < nu; ++a) {
      const Vec<nu> step = dr * Vec<nu>::Unit(a);
      const double fd = (W<K>((x + step).norm(), h) - W<K>((x - step).norm(), h)) / (2 * dr);
      err_grad = std::max(err_grad, std::abs(grad[a] - fd));
    }
  }
  return {err_r / scale_r, err_h / scale_h, err_identity / scale_h, err_grad / scale_r};
}

template <Kernel K>
double lattice_error(double eta) {
  constexpr int nu = K::dimension;
  const double h = eta;  // unit spacing
  const int n = static_cast<int>(std::ceil(K::Gamma * h));
  const int side = 2 * n + 1;
  int count = 1;
  for (int d = 0; d < nu; ++d) count *= side;
  double sum = 0;
  for (int index = 0; index < count; ++index) {
    Vec<nu> x;
    int rest = index;
    for (int d = 0; d < nu; ++d) {
      x[d] = rest % side - n;
      rest /= side;
    }
    sum += W<K>(x.norm(), h);
  }
  return sum - 1;
}

template <Kernel K>
double lattice_bound(double eta) {
  // TV of dW/dx over the line = 2 TV of dW/dr over [0, H]; sampled finely (a sampled TV is a
  // lower bound, short of the true one by O(sample^2) relative near the extremum).
  const double h = eta, H = K::Gamma * h;
  constexpr int n = 100000;
  double tv = 0, previous = dW_dr<K>(0, h);
  for (int i = 1; i <= n; ++i) {
    const double current = dW_dr<K>(H * i / n, h);
    tv += std::abs(current - previous);
    previous = current;
  }
  return 2 * tv / 8;
}

}  // namespace

double derivative_tolerance() {
  return fd_step * fd_step / 6 * 600 + 100 * std::numeric_limits<double>::epsilon() / fd_step;
}

double DerivativeErrors::worst() const {
  return std::max({dW_dr, dW_dh, dW_dh_identity, grad_W});
}

double normalisation_integral(std::string_view kernel, int dim, double h) {
  return with_kernel_in(kernel, dim, [h]<class K>() { return normalisation<K>(h); });
}

double gamma_by_quadrature(std::string_view kernel, int dim) {
  return with_kernel_in(kernel, dim, []<class K>() { return gamma_quadrature<K>(); });
}

DerivativeErrors derivative_errors(std::string_view kernel, int dim) {
  return with_kernel_in(kernel, dim, []<class K>() { return derivatives<K>(); });
}

KernelCheck check_kernel(std::string_view kernel, int dim) {
  return with_kernel_in(kernel, dim, []<class K>() {
    KernelCheck c;
    c.kernel = std::string(K::name);
    c.dimension = K::dimension;
    c.C = K::C;
    c.Gamma = K::Gamma;
    c.norm_error = std::abs(normalisation<K>(1.0) - 1);
    c.gamma_error = std::abs(gamma_quadrature<K>() - K::Gamma) / K::Gamma;
    c.derivative_error = derivatives<K>().worst();
    return c;
  });
}

std::vector<KernelCheck> check_all_kernels() {
  std::vector<KernelCheck> out;
  for (std::string_view name : kernel_names())
    for (int dim = 1; dim <= 3; ++dim) out.push_back(check_kernel(name, dim));
  return out;
}

double lattice_density_error(std::string_view kernel, int dim, double eta) {
  return with_kernel_in(kernel, dim, [eta]<class K>() { return lattice_error<K>(eta); });
}

double lattice_error_bound_1d(std::string_view kernel, double eta) {
  return with_kernel<1>(kernel, [eta]<class K>() { return lattice_bound<K>(eta); });
}

}  // namespace hydro::kernels
