# What mission_planner did with a truck order sent on its orders topic (the submit_order service answers the same).
string source
bool accepted
string reason            # why it was refused: "source:line: what is wrong"; empty when accepted
uint32[] mission_ids     # the missions it added
