// The ODE world: its construction from a floorplan, lane graph and start poses, and stepping. Each concern's parts
// are in the file of its name (walls, vehicles, contacts, pallets, odometry, ray_cast); world_impl.h holds the
// state they share.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "world_impl.h"

namespace ode_simulator
{
namespace
{
void initOde()
{
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

}  // namespace

World::World(const map_processing::Floorplan& plan, const map_processing::LaneGraph& graph, const WorldParams& params,
             const std::vector<Pose2>& starts)
  : params_(params)
{
  const std::string invalid = params.validate();
  if (!invalid.empty())
    throw std::invalid_argument("ode_simulator: " + invalid);
  initOde();
  impl_ = std::make_unique<Impl>(params_);
  Impl& w = *impl_;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -9.81);
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, 1e-5);
  dWorldSetQuickStepNumIterations(w.world, params.solver_iterations);
  dWorldSetContactMaxCorrectingVel(w.world, 1.0);
  dWorldSetContactSurfaceLayer(w.world, 0.001);
  w.createWallSpace(plan);
  w.dynamic_space = dHashSpaceCreate(nullptr);
  dHashSpaceSetLevels(w.dynamic_space, -1, 2);
  w.contacts = dJointGroupCreate(0);
  w.ground = dCreatePlane(nullptr, 0, 0, 1, 0);
  w.createRay();
  w.addWalls(plan, wall_boxes_);
  w.vehicles.resize(starts.size());
  for (std::size_t v = 0; v < starts.size(); ++v)
    w.addVehicle(v, starts[v]);
  w.addStations(graph);
  w.produce();  // a pallet at each loading station from time 0
}

World::~World()
{
  if (!impl_)
    return;
  dJointGroupDestroy(impl_->contacts);
  dGeomDestroy(impl_->ray);
  dGeomDestroy(impl_->ground);
  for (auto& v : impl_->vehicles)
    for (int i = 0; i < 2; ++i)
    {
      dGeomDestroy(v.wheel_geoms[i]);
      dGeomDestroy(v.casters[i]);
    }
  dSpaceDestroy(impl_->dynamic_space);  // destroys the geoms in it (cleanup mode is on by default)
  dSpaceDestroy(impl_->static_space);
  dWorldDestroy(impl_->world);  // and the bodies and joints
}

void World::step(double dt)
{
  if (!(dt > 0.0))
    return;
  Impl& w = *impl_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / params_.step_s - 1e-9)));
  const double h = dt / n;
  // ODE's QuickStep shuffles constraints with one global generator: keep our own sequence, so a
  // world's trajectory does not depend on other worlds stepped in the same process.
  const unsigned long outer_seed = dRandGetSeed();
  dRandSetSeed(w.seed);
  for (int i = 0; i < n; ++i)
  {
    w.time = time_;
    w.produce();
    for (std::size_t v = 0; v < w.vehicles.size(); ++v)
      if (w.vehicles[v].lift.busy && time_ >= w.vehicles[v].lift_done_at - 1e-9)
        w.finishLift(v);
    w.collide();
    dWorldQuickStep(w.world, h);
    dJointGroupEmpty(w.contacts);
    w.integrateOdometry(h);
    time_ += h;
    w.time = time_;
    w.trackApproach();
  }
  w.seed = dRandGetSeed();
  dRandSetSeed(outer_seed);
  w.time = time_;
}

}  // namespace ode_simulator
