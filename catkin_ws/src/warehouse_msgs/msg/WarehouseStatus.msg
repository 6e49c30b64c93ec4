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
Metrics metrics          # the live Table III figures
uint32 rejected_events   # out-of-order or duplicate events ignored so far
