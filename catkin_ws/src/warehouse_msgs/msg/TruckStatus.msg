# A truck (unloading station): what it ordered and what it got, in the order it got it.
string name
uint32 node
uint32 ordered
uint32 loaded
int64[] pallet_ids       # in loading order
string[] pallet_types
uint32[] stops
float64[] times          # s, when each was delivered
string loading           # Table II notation, from the door (stop 1 first), '-' between stops
uint32 order_violations
TruckVisit[] visits      # the orders it loads one after another, in that order: those gone, the one loading, those waiting
