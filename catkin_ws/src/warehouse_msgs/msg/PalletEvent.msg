# A pallet's life: produced at a loading station, picked, delivered to a truck.
uint8 PRODUCED=0
uint8 PICKED=1
uint8 DELIVERED=2
uint8 UNDELIVERABLE=3    # reported with a reason; never silently dropped
uint8 RETURNED=4         # a vehicle gave its mission back before picking (reason): it is pending again
uint8 STRANDED=5         # its vehicle broke down with it on board (reason says where): the mission is pending again

Header header
uint64 seq               # the publisher's running number (1, 2, ...): listeners can tell they saw them all
uint8 kind
uint32 pallet_id
string pallet_type
string station           # where it happened
string vehicle
int64 mission_id
string truck
uint32 stop
string reason            # UNDELIVERABLE, RETURNED and STRANDED
