# One truck order at its truck's place: a truck announced when the order is accepted, loading once the orders before
# it at that place are in, gone when its last pallet is loaded (or reported undeliverable). The order files a run
# starts with are the first visits, announced at 0.
uint8 WAITING=0          # announced, behind another truck at the same place
uint8 LOADING=1
uint8 LEFT=2
string source            # the order's file name, or who sent it
uint8 state
float64 announced_s
float64 left_s           # when its last pallet was loaded or reported; -1 until then
uint32 pallets           # ordered
uint32 loaded
uint32 undeliverable     # reported undeliverable by the planner, with a reason
