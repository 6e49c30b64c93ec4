# A loading station: its stock and what has left it.
string name
string pallet_type
uint32 node
uint32 stock             # produced and not yet picked (PRODUCED events), 0 if nobody reports them
uint32 picked
uint32 pending           # missions still to be picked here
