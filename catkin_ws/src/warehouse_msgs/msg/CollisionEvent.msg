# A contact between two vehicles, or a vehicle and a wall (from the simulator or a monitor).
Header header
string a
string b                 # vehicle name, or "wall"
geometry_msgs/Point position
