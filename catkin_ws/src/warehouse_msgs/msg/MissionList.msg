# Every mission of a run's truck orders (warehouse_status, latched), so a late listener or a bag
# knows what each mission carries where even if it missed the planner's first assignments.
Header header
Mission[] missions
