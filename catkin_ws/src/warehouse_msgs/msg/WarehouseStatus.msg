# warehouse_status's state of the whole warehouse (paper Fig. 2, "Warehouse status").
Header header
string map_name
VehicleStatus[] vehicles
StationStatus[] stations
TruckStatus[] trucks
uint32 missions_pending
uint32 missions_active
uint32 missions_done
uint32 missions_undeliverable
int64[] pending_ids      # the missions in each phase as warehouse_status has seen them
int64[] active_ids
int64[] done_ids
int64[] undeliverable_ids
Metrics metrics          # the live Table III figures
uint32 rejected_events   # out-of-order or duplicate events ignored so far
