# A set of vehicles, e.g. those mission_planner keeps out of service (vehicles_out_of_service, latched).
Header header
string[] vehicles
