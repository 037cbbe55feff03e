#include "scene/scene_stages.hpp"

namespace poroheart {

std::vector<Stage*> SceneStages::in_order() const {
  std::vector<Stage*> stages;
  if (activation && !activation->empty()) stages.push_back(activation.get());
  if (electrophysiology) stages.push_back(electrophysiology.get());
  if (mechanics) stages.push_back(mechanics.get());
  return stages;
}

SceneStages build_scene_stages(const Scene& scene, const Mesh& mesh, const Topology& topo, MPI_Comm comm,
                               std::shared_ptr<const FiberField> fibers) {
  SceneStages s;
  SolidOptions solid = scene.solid;
  solid.fibers = fibers;
  if (scene.mechanics) {
    const int globals = scene.circulation ? static_cast<int>(scene.circulation->model->states().size())
                        : scene.contact ? static_cast<int>(contact_slave_nodes(mesh, scene.contact->slave_tag, comm))
                                        : 0;
    s.dofs = std::make_unique<DofLayout>(build_dof_layout(mesh, topo, scene.solid.has_pressure(), comm, globals,
                                                         pressure_cells(mesh, scene.materials, scene.solid)));
    s.problem = std::make_unique<SolidProblem>(mesh, topo, *s.dofs, scene.materials, scene.bcs, solid);
    if (scene.circulation)
      s.circulation = std::make_unique<CirculationProblem>(*s.problem, scene.circulation->model,
                                                           scene.circulation->cavities, scene.circulation->preload);
    if (!scene.interfaces.empty()) s.tying = std::make_unique<TiedProblem>(*s.problem, scene.interfaces);
    if (scene.contact) s.contact = std::make_unique<ContactProblem>(*s.problem, *scene.contact);
    NonlinearProblem& solved = s.circulation ? static_cast<NonlinearProblem&>(*s.circulation)
                               : s.tying     ? static_cast<NonlinearProblem&>(*s.tying)
                               : s.contact   ? static_cast<NonlinearProblem&>(*s.contact)
                                             : *s.problem;
    s.newton = std::make_unique<NewtonSolver>(solved, scene.newton, scene.linear);
    s.activation = std::make_unique<ActivationStage>(*s.problem, scene.time.cell);
    s.mechanics = std::make_unique<MechanicsStage>(*s.problem, *s.newton, scene.time.theta, s.circulation.get(),
                                                   s.tying.get(), s.contact.get());
  }
  if (scene.electrophysiology) {
    ElectrophysiologyOptions ep = *scene.electrophysiology;
    if (ep.fibers) ep.fibers = fibers;  // else the block's uniform frame
    s.ep = std::make_unique<Monodomain>(mesh, std::move(ep), comm);
    s.electrophysiology = std::make_unique<MonodomainStage>(*s.ep, s.problem.get());
  }
  return s;
}

}  // namespace poroheart
