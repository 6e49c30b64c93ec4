# A node of the lane graph: an intersection or a station (one vehicle at a time).
uint8 INTERSECTION=0
uint8 LOADING=1
uint8 UNLOADING=2
uint8 DOCK=3

uint32 id
float64 x            # m, map frame
float64 y
uint8 kind
string name          # station name (Loading-A, Truck-1, Dock-1); empty for intersections
string pallet_type   # LOADING only
