#include "algorithms/registration/backend.hpp"

#include "algorithms/registration/guards.hpp"

namespace bathbench {

RegistrationResult Backend::align(const Cloud& source, const Cloud& target,
                                  const Eigen::Isometry3d& T_guess) {
  check_guess(T_guess);
  const CloudShape source_shape = check_input(source, "source");
  const CloudShape target_shape = check_input(target, "target");
  // Non-finite points are dropped here; the copy is made only when there are some, so that
  // good input reaches the backend untouched.
  const bool clean =
      source_shape.finite == source.points.size() && target_shape.finite == target.points.size();
  RegistrationResult result = clean ? align_impl(source, target, T_guess)
                                    : align_impl(finite_only(source), finite_only(target), T_guess);
  check_output(result, T_guess, source_shape, target_shape, !keeps_guess_by_design());
  return result;
}

}  // namespace bathbench
