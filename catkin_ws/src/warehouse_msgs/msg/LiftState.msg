# A vehicle's lift, published by its driver (ode_simulator or a robot's lift driver) whenever it
# changes and after each LiftCommand: the answer to a command is the first LiftState whose
# command_count has reached that command.
Header header
uint32 command_count     # LiftCommands received so far
bool up                  # the lift is raised (or rising)
bool busy                # the lift is travelling
bool loaded              # a pallet is on the lift
string pallet_type       # its type, if loaded
bool ok                  # the last command was carried out
string reason            # why it was refused (no pallet here, not at a truck, ...)
