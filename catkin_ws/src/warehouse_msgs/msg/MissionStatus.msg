# The planner's progress.
Header header
uint32 pending           # not yet assigned
uint32 assignable        # of those, released now (the loading order allows them)
uint32 active            # assigned, not delivered
uint32 done
uint32 undeliverable
Mission[] missions_pending
uint32[] deliverable     # active missions whose truck may take the pallet now (loading order)
uint64 answers           # the vehicle_states revision this status answers (0: not an answer)
uint32[] undeliverable_ids      # the missions reported undeliverable
string[] undeliverable_reasons  # why, in the same order
