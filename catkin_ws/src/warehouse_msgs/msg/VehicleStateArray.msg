Header header
VehicleState[] vehicles
