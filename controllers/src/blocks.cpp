#include "vsim/controllers/blocks.hpp"

#include <algorithm>
#include <cmath>

#include "vsim/lti/algebra.hpp"

namespace vsim::controllers {
namespace {

const char* kind_name(Composition k) {
  switch (k) {
    case Composition::Series:
      return "series";
    case Composition::Parallel:
      return "parallel";
    case Composition::Diag:
      return "diag";
    case Composition::Stack:
      return "stack";
  }
  return "?";
}

}  // namespace

LtiController::LtiController(lti::StateSpace ss, std::vector<std::string> names)
    : ss_(std::move(ss)), names_(std::move(names)) {
  const Eigen::Index n = ss_.A.rows();
  try {
    ss_.check();
  } catch (const lti::Error& e) {
    throw ControllerError(e.what());
  }
  if (!ss_.A.allFinite() || !ss_.B.allFinite() || !ss_.C.allFinite() || !ss_.D.allFinite())
    throw ControllerError("state-space matrices have non-finite entries");
  if (ss_.D.size() == 0 && ss_.D.rows() == 0)
    throw ControllerError("a controller needs at least one output");
  if (!names_.empty() && static_cast<Eigen::Index>(names_.size()) != n)
    throw ControllerError("state names do not match the number of states");
}

std::vector<std::string> LtiController::state_names() const {
  return names_.empty() ? Controller::state_names() : names_;
}

void LtiController::derivatives(double, const double* x, const double* y, double* xdot) const {
  const Eigen::Index n = ss_.A.rows();
  if (n == 0) return;
  Eigen::Map<Eigen::VectorXd>(xdot, n).noalias() =
      ss_.A * Eigen::Map<const Eigen::VectorXd>(x, n) +
      ss_.B * Eigen::Map<const Eigen::VectorXd>(y, ss_.B.cols());
}

void LtiController::outputs(double, const double* x, const double* y, double* u) const {
  const Eigen::Index n = ss_.A.rows();
  Eigen::Map<Eigen::VectorXd> uv(u, ss_.D.rows());
  uv.noalias() = ss_.D * Eigen::Map<const Eigen::VectorXd>(y, ss_.D.cols());
  if (n > 0) uv.noalias() += ss_.C * Eigen::Map<const Eigen::VectorXd>(x, n);
}

CompositeController::CompositeController(Composition kind,
                                         std::vector<std::shared_ptr<Controller>> parts,
                                         std::vector<std::string> names)
    : kind_(kind), parts_(std::move(parts)), names_(std::move(names)) {
  if (parts_.empty()) throw ControllerError(std::string(kind_name(kind)) + ": no parts");
  if (names_.size() != parts_.size()) {
    names_.clear();
    for (std::size_t k = 0; k < parts_.size(); ++k) names_.push_back("b" + std::to_string(k + 1));
  }
  auto sizes = [](const Controller& c) {
    return std::to_string(c.num_inputs()) + " inputs, " + std::to_string(c.num_outputs()) +
           " outputs";
  };
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Controller& p = *parts_[k];
    nx_ += p.num_states();
    if (k == 0) {
      ny_ = p.num_inputs();
      nu_ = p.num_outputs();
      continue;
    }
    const Controller& prev = *parts_[k - 1];
    const std::string where = std::string(kind_name(kind)) + " part " + std::to_string(k + 1) +
                              " ('" + names_[k] + "', " + sizes(p) + ")";
    switch (kind) {
      case Composition::Series:
        if (p.num_inputs() != prev.num_outputs())
          throw ControllerError(where + " follows a part with " +
                                std::to_string(prev.num_outputs()) +
                                " outputs; its inputs must match");
        nu_ = p.num_outputs();
        break;
      case Composition::Parallel:
        if (p.num_inputs() != ny_ || p.num_outputs() != nu_)
          throw ControllerError(where + ": parallel parts need the same sizes as part 1 (" +
                                sizes(*parts_[0]) + ")");
        break;
      case Composition::Diag:
        ny_ += p.num_inputs();
        nu_ += p.num_outputs();
        break;
      case Composition::Stack:
        if (p.num_inputs() != ny_)
          throw ControllerError(where + ": stacked parts need the inputs of part 1 (" +
                                std::to_string(ny_) + ")");
        nu_ += p.num_outputs();
        break;
    }
  }
}

bool CompositeController::direct_feedthrough() const {
  if (kind_ == Composition::Series)
    return std::all_of(parts_.begin(), parts_.end(),
                       [](const auto& p) { return p->direct_feedthrough(); });
  return std::any_of(parts_.begin(), parts_.end(),
                     [](const auto& p) { return p->direct_feedthrough(); });
}

std::vector<std::string> CompositeController::state_names() const {
  std::vector<std::string> n;
  for (std::size_t k = 0; k < parts_.size(); ++k)
    for (const auto& s : parts_[k]->state_names()) n.push_back(names_[k] + "." + s);
  return n;
}

void CompositeController::propagate(double t, const double* x, const double* y,
                                    std::vector<Eigen::VectorXd>& ins,
                                    std::vector<Eigen::VectorXd>& outs) const {
  ins.resize(parts_.size());
  outs.resize(parts_.size());
  int yo = 0, xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Controller& p = *parts_[k];
    if (kind_ == Composition::Series && k > 0)
      ins[k] = outs[k - 1];
    else if (kind_ == Composition::Diag) {
      ins[k] = Eigen::Map<const Eigen::VectorXd>(y + yo, p.num_inputs());
      yo += p.num_inputs();
    } else
      ins[k] = Eigen::Map<const Eigen::VectorXd>(y, p.num_inputs());
    outs[k].resize(p.num_outputs());
    p.outputs(t, x + xo, ins[k].data(), outs[k].data());
    xo += p.num_states();
  }
}

void CompositeController::derivatives(double t, const double* x, const double* y,
                                      double* xdot) const {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  int xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    parts_[k]->derivatives(t, x + xo, ins[k].data(), xdot + xo);
    xo += parts_[k]->num_states();
  }
}

void CompositeController::outputs(double t, const double* x, const double* y, double* u) const {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  Eigen::Map<Eigen::VectorXd> uv(u, nu_);
  switch (kind_) {
    case Composition::Series:
      uv = outs.back();
      break;
    case Composition::Parallel:
      uv.setZero();
      for (const auto& o : outs) uv += o;
      break;
    case Composition::Diag:
    case Composition::Stack: {
      Eigen::Index o = 0;
      for (const auto& v : outs) {
        uv.segment(o, v.size()) = v;
        o += v.size();
      }
      break;
    }
  }
}

double CompositeController::sample_period() const {
  double period = 0.0;
  for (const auto& p : parts_) {
    const double s = p->sample_period();
    if (s <= 0) continue;
    if (period > 0 && std::fabs(s - period) > 1e-12 * period)
      throw ControllerError("sampled parts of one controller must share one rate");
    period = s;
  }
  return period;
}

void CompositeController::sample(double t, const double* x, const double* y) {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  int xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    parts_[k]->sample(t, x + xo, ins[k].data());
    xo += parts_[k]->num_states();
  }
}

std::shared_ptr<Controller> compose(Composition kind,
                                    const std::vector<std::shared_ptr<Controller>>& parts,
                                    const std::vector<std::string>& part_names) {
  // Sizes are checked by the generic composite first (one set of messages).
  auto generic = std::make_shared<CompositeController>(kind, parts, part_names);
  if (!std::all_of(parts.begin(), parts.end(), [](const auto& p) { return p->linear(); }))
    return generic;
  lti::StateSpace s = *parts[0]->linear();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const lti::StateSpace& b = *parts[k]->linear();
    switch (kind) {
      case Composition::Series:
        s = lti::series(s, b);
        break;
      case Composition::Parallel:
        s = lti::parallel(s, b);
        break;
      case Composition::Diag:
        s = lti::block_diagonal(s, b);
        break;
      case Composition::Stack:
        s = lti::stack_outputs(s, b);
        break;
    }
  }
  return std::make_shared<LtiController>(std::move(s), generic->state_names());
}

}  // namespace vsim::controllers
