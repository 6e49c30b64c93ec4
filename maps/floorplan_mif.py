"""Writes a rectangular hall as a MIF/MID floorplan (map_processing's roles): the make_*.py scripts' one writer."""


def write_hall(stem, width, height, obstacles, stations):
    """obstacles: (kind, name, (x1, y1, x2, y2)) with kind Rect or Ellipse; stations: (role, name, x, y)."""
    mif = ["Version 300", 'Charset "Neutral"', "Delimiter \",\"", 'CoordSys NonEarth Units "m"',
           "Columns 2", "  Role Char(16)", "  Name Char(32)", "Data",
           "Region 1", "  4", "0 0", f"{width:g} 0", f"{width:g} {height:g}", f"0 {height:g}"]
    mid = ['"Room","Hall"']
    for kind, name, (a, b, c, d) in obstacles:
        mif.append(f"{kind} {a:.3f} {b:.3f} {c:.3f} {d:.3f}")
        mid.append(f'"Obstacle","{name}"')
    for role, name, sx, sy in stations:
        mif.append(f"Point {sx:.3f} {sy:.3f}")
        mid.append(f'"{role}","{name}"')
    with open(stem + ".mif", "w") as f:
        f.write("\n".join(mif) + "\n")
    with open(stem + ".mid", "w") as f:
        f.write("\n".join(mid) + "\n")
