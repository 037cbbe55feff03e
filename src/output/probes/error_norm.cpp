// error_norm: the distance of the solution from an exact one given as expressions of x, y, z, t
// (a manufactured solution, tools/mms/), over the reference domain:
//   field: displacement, norm: L2   ||u_h - u||  = (int |u_h - u|^2 dV)^1/2            (mm^4 -> mm^2.5)
//   field: displacement, norm: H1   |u_h - u|_1  = (int |Grad u_h - Grad u|^2 dV)^1/2 (Frobenius)
//   field: pressure,     norm: L2   ||p_h - p||  = (int (p_h - p)^2 dV)^1/2
//   field: potential,    norm: L2   ||V_h - V||, or H1: |V_h - V|_1 (the monodomain's V, mV)
// `exact` gives u (one expression per component), p or V; H1 also needs `gradient`, the rows
// dU_i/dX_j of Grad u, or the components of Grad V. The integrals use a quadrature of `degree` (default 6) on every cell,
// independent of the solver's rule.
#include "fem/quadrature.hpp"
#include "fem/reference_element.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "physics/point_kinematics.hpp"

namespace poroheart {
namespace {

class ErrorNorm : public Probe {
 public:
  explicit ErrorNorm(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    dim_ = scene.mesh.dim;
    const std::string field =
        block.choice("field", std::string("displacement"), {"displacement", "pressure", "potential"});
    pressure_ = field == "pressure";
    potential_ = field == "potential";
    gradient_ = block.choice("norm", std::string("L2"), {"L2", "H1"}) == "H1";
    degree_ = block.integer("degree", 6, Range::closed(1, kMaxQuadratureDegree));
    if (potential_) {
      require(scene.electrophysiology, block, "electrophysiology");
      if (gradient_)
        exact_ = read_expressions(block.child("gradient"), dim_, "the exact potential gradient (mV/mm)");
      else
        exact_.push_back(std::make_shared<const Expression>(block.child("exact"), "the exact potential (mV)"));
      return;
    }
    require(scene.mechanics, block, "mechanics (a materials block)");
    if (pressure_) {
      require(scene.pressure_field, block, "a pressure field (perfusion or the mixed formulation)");
      if (gradient_) block.child("norm").fail("the pressure's error is measured in L2 only");
      exact_.push_back(std::make_shared<const Expression>(block.child("exact"), "the exact pressure (kPa)"));
      return;
    }
    if (!gradient_) {
      exact_ = read_expressions(block.child("exact"), dim_, "the exact displacement (mm)");
      return;
    }
    const ConfigNode rows = block.child("gradient");
    if (!rows.is_sequence() || static_cast<int>(rows.items().size()) != dim_)
      rows.fail("expected " + std::to_string(dim_) + " rows [dU_i/dX_1, ..], one per displacement component");
    for (const ConfigNode& row : rows.items()) {
      const auto g = read_expressions(row, dim_, "the exact displacement gradient (-)");
      exact_.insert(exact_.end(), g.begin(), g.end());
    }
    if (block.has("exact")) block.child("exact").fail("the H1 seminorm reads `gradient`, not `exact`");
  }

  std::vector<double> evaluate(const ProbeInputs& in) const override {
    if (potential_) return {std::sqrt(in.sum(potential_error(in)))};
    double sum = 0.0;
    GradientMatrix G;
    in.problem->visit_cells(in.mechanics->displacement(), in.t, [&](std::size_t, const SolidCellInput& c) {
      const Tabulation& tab = tabulate(c.type, degree_);
      const Tabulation& ptab = tabulate(linear_type(c.type), degree_);
      for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
        double detJ0 = 0.0;
        reference_gradients(tab.dN[q], c.X, G, detJ0);
        const double w = tab.rule->weights[q] * detJ0;
        const Vec3 X = c.X.transpose() * tab.N[q];
        if (pressure_) {
          const double e = c.p.dot(ptab.N[q]) - (*exact_[0])(in.t, X);
          sum += w * e * e;
          continue;
        }
        if (!gradient_) {
          const Vec3 u = c.u.transpose() * tab.N[q];
          for (int i = 0; i < dim_; ++i) {
            const double e = u(i) - (*exact_[static_cast<std::size_t>(i)])(in.t, X);
            sum += w * e * e;
          }
          continue;
        }
        const Mat3 grad_u = c.u.transpose() * G;  // dU_i/dX_j
        for (int i = 0; i < dim_; ++i)
          for (int j = 0; j < dim_; ++j) {
            const double e = grad_u(i, j) - (*exact_[static_cast<std::size_t>(i * dim_ + j)])(in.t, X);
            sum += w * e * e;
          }
      }
    });
    return {std::sqrt(in.sum(sum))};
  }

 private:
  // This rank's part of the squared norm of V_h - V over the monodomain's cells (P1 on corners, on
  // the mesh it runs on).
  double potential_error(const ProbeInputs& in) const {
    const Mesh& mesh = in.ep->mesh();
    const auto& cells = in.ep->dofs().my_cells;
    std::vector<std::int64_t> nodes;
    for (auto c : cells)
      for (auto n : mesh.cells.cell(c)) nodes.push_back(n);
    std::vector<double> V, activation, tension;
    in.ep->node_fields(nodes, V, activation, tension);
    const Tabulation& tab = tabulate(mesh.cells.type, degree_);
    const int nn = nodes_per_cell(mesh.cells.type);
    NodeMatrix X(nn, 3);
    Eigen::VectorXd Ve(nn);
    GradientMatrix G;
    double sum = 0.0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto cell = mesh.cells.cell(cells[i]);
      for (int a = 0; a < nn; ++a) {
        X.row(a) = mesh.X[cell[a]].transpose();
        Ve(a) = V[i * static_cast<std::size_t>(nn) + static_cast<std::size_t>(a)];
      }
      for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
        double detJ0 = 0.0;
        reference_gradients(tab.dN[q], X, G, detJ0);
        const double w = tab.rule->weights[q] * detJ0;
        const Vec3 Xq = X.transpose() * tab.N[q];
        if (!gradient_) {
          const double e = Ve.dot(tab.N[q]) - (*exact_[0])(in.t, Xq);
          sum += w * e * e;
          continue;
        }
        const Vec3 grad_V = G.transpose() * Ve;
        for (int j = 0; j < dim_; ++j) {
          const double e = grad_V(j) - (*exact_[static_cast<std::size_t>(j)])(in.t, Xq);
          sum += w * e * e;
        }
      }
    }
    return sum;
  }

  int dim_ = 3, degree_ = 6;
  bool pressure_ = false, potential_ = false, gradient_ = false;
  std::vector<std::shared_ptr<const Expression>> exact_;
};

}  // namespace

void register_error_norm(Registry<Probe>& r) {
  r.add<ErrorNorm>("error_norm", "distance from an exact solution: L2 of u, p or V, or the H1 seminorm of u or V", {},
                   {{"field", "displacement (default) | pressure | potential"},
                    {"norm", "L2 (default) | H1 (the seminorm of Grad u or Grad V)"},
                    {"exact", "the exact u (a list, one expression per component), p or V, in x, y, z (mm), t (s)"},
                    {"gradient", "H1: the exact Grad u, rows [dU_i/dX_1, ..], or Grad V [dV/dX_1, ..]"},
                    {"degree", "quadrature degree of the integrals (default 6)"}});
}

}  // namespace poroheart
