#pragma once
/// The vehicle dimensions and distances the physical resource model is built for.

namespace task_scheduler
{
/// Vehicle dimensions for conflict zones and stopping places.
struct ArcSpacing
{
  double vehicle_length = 0.762;
  double vehicle_width = 0.635;
  /// Kept between vehicles queued one behind the other on an arc (the simulators' bumper keeps 0.3 m).
  double gap = 0.3;
  /// Kept between the footprints of vehicles on different resources, whatever they do there: stand, turn in
  /// place, drive. The lane builder's safety margin keeps the same from walls.
  double clearance = 0.1;
  /// Centre distance at which two vehicles are clear of each other whatever their headings.
  double separation() const;
  /// Centre distance between vehicles queued one behind the other on an arc.
  double spacing() const { return vehicle_length + gap; }
};

}  // namespace task_scheduler
