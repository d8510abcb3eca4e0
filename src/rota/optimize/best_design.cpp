#include "rota/optimize/best_design.hpp"

namespace rota::optimize {

void BestDesign::offer(const Eigen::VectorXd& x, const Evaluation& e) {
  if (!e.ok) return;
  bool better = empty_;
  if (!better) {
    const bool f_new = is_feasible(e, tolerance_), f_old = is_feasible(evaluation_, tolerance_);
    if (f_new != f_old)
      better = f_new;
    else if (f_new)
      better = e.objective < evaluation_.objective;
    else
      better = max_constraint(e) < max_constraint(evaluation_);
  }
  if (!better) return;
  empty_ = false;
  x_ = x;
  evaluation_ = e;
}

}  // namespace rota::optimize
