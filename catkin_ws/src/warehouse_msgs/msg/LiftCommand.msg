# Raise or lower a vehicle's lift.
bool up
