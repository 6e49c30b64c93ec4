# The planner's progress.
Header header
uint32 pending           # not yet assigned
uint32 active            # assigned, not delivered
uint32 done
uint32 undeliverable
Mission[] missions_pending
