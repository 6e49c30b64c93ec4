# A lane between two nodes; two-way unless oneway (then it runs from -> to).
uint32 id
uint32 from
uint32 to
float64 length                 # m along points
uint32 capacity                # vehicles it can hold at once (>= 1)
bool oneway
geometry_msgs/Point[] points   # geometry from -> to, endpoints included (z = 0)
