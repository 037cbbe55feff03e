// The `solver` block of a scene: Newton's tolerances, line search, Jacobian reuse and predictor, and the
// linear solver.
#include "scene/readers.hpp"

namespace poroheart {

void read_solver(const ConfigNode& node, Scene& scene) {
  if (auto n = node.optional_child("newton")) {
    scene.newton.rtol = n->number("rtol", scene.newton.rtol, Range::positive());
    scene.newton.atol = n->number("atol", scene.newton.atol, Range::positive());
    scene.newton.stol = n->number("stol", scene.newton.stol, Range::non_negative());
    scene.newton.max_iterations = n->integer("max_iterations", scene.newton.max_iterations, Range::closed(1, 1000));
    scene.newton.line_search = n->choice("line_search", scene.newton.line_search, {"bt", "basic", "l2", "cp"});
    scene.newton.jacobian_reuse = n->number("jacobian_reuse", 0.0, {0.0, 1.0, false, true});
    scene.newton.predictor = n->flag("predictor", scene.newton.predictor);
  }
  if (auto l = node.optional_child("linear")) {
    scene.linear.type = l->choice("type", scene.linear.type, {"direct", "gamg", "hypre", "fieldsplit"});
    scene.linear.rtol = l->number("rtol", scene.linear.rtol, {0.0, 1.0, true, true});
    scene.linear.petsc_options = l->string("petsc_options", "");
    scene.linear.refactor_after = l->integer("refactor_after", 0, Range::closed(0, 1000));
    scene.linear.factorization = l->choice("factorization", scene.linear.factorization, {"lu", "ldlt"});
    if (scene.linear.factorization != "lu" && scene.linear.type != "direct")
      l->child("factorization").fail("factorization chooses the direct solver's: it needs type direct");
    if (scene.linear.refactor_after > 0 && scene.linear.type != "direct")
      l->child("refactor_after").fail("refactor_after keeps an LU factorisation: it needs type direct");
    scene.linear.matrix_free = l->choice("operator", "assembled", {"assembled", "matrix_free"}) == "matrix_free";
    if (scene.linear.matrix_free && scene.linear.refactor_after == 0)
      l->child("operator").fail("operator matrix_free preconditions GMRES by a kept factorisation: it needs "
                                "type direct and refactor_after > 0");
    if (scene.linear.type == "fieldsplit" && !scene.solid.has_pressure())
      l->child("type").fail("fieldsplit needs a pressure field to split off (the mixed formulation or perfusion)");
    if (scene.linear.type == "gamg" && scene.solid.has_pressure())
      l->child("type").fail("gamg is for displacement-only systems; use fieldsplit or direct with a pressure field");
  }
  scene.solid.min_jacobian = node.number("min_jacobian", scene.solid.min_jacobian, {0.0, 1.0, false, true});
}

}  // namespace poroheart
