#pragma once
// The fields of a scene and the stages that advance them, built from the scene on a mesh: the
// solid (dof layout, solid problem with what couples to it: 0D circulation, mortar tying or
// contact, one monolithic solve; its Newton solver, the regions' activation, the mechanics stage)
// and the monodomain. Only what the scene names is built. run_scene builds them once on the
// scene's mesh and adds the output; the unloading (scene/unloading.hpp) builds them once per
// iteration on the reference it tries.
#include <memory>
#include <vector>

#include "scene/scene.hpp"
#include "time/activation_stage.hpp"
#include "time/mechanics_stage.hpp"
#include "time/monodomain_stage.hpp"

namespace poroheart {

struct SceneStages {
  std::unique_ptr<DofLayout> dofs;
  std::unique_ptr<SolidProblem> problem;
  std::unique_ptr<CirculationProblem> circulation;
  std::unique_ptr<TiedProblem> tying;
  std::unique_ptr<ContactProblem> contact;
  std::unique_ptr<NewtonSolver> newton;
  std::unique_ptr<ActivationStage> activation;
  std::unique_ptr<MechanicsStage> mechanics;
  std::unique_ptr<Monodomain> ep;
  std::unique_ptr<MonodomainStage> electrophysiology;

  // The stages in their splitting order: activation, electrophysiology, mechanics (those built).
  std::vector<Stage*> in_order() const;
};

// Collective over comm. mesh and topo (of the scene's mesh, build_topology) must outlive the
// result. fibers: the field the solid and the monodomain use, the scene's (scene.solid.fibers) or
// that field on an unloaded reference (fibers/pull_back.hpp).
SceneStages build_scene_stages(const Scene& scene, const Mesh& mesh, const Topology& topo, MPI_Comm comm,
                               std::shared_ptr<const FiberField> fibers);

}  // namespace poroheart
