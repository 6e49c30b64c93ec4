# One pallet to move: from the input (loading) station to the output (truck).
uint32 id
string pallet_type
string input_station     # Loading-<type>
string output_station    # truck name
uint32 stop              # truck stop the pallet belongs to (1..n)
uint32 group             # loading group index at that truck (0 is loaded first)
