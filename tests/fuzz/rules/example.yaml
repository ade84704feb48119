# Labels for the bundled example aircraft (data/example/aircraft.obj).
#
# Each rule is a case-insensitive regular expression matched against the part
# name and the material name; the first rule that matches wins. Order matters:
# "door" before the fuselage rule (doors are skin patches), "winglet" before
# "wing", and "wing_fairing" is caught by the fuselage rule before "wing".
# The example has no materials, so only part names decide (assimp names the
# implicit material "DefaultMaterial", which no rule matches).
# Labels are the paper's Table 1.
parts:
  - {match: "gear|light", drop: true}          # light_beacon_top, light_beacon_bottom
  - {match: "door|hatch", label: hatch}        # door_left_1..4, door_right_1..4, cargo_door_fwd/aft
  - {match: "window", label: window}           # window_{left,right}_{lower,upper}
  - {match: "radome|nose", label: nose}        # nose_radome
  - {match: "fuse|body|fairing|tail_cone", label: fuselage}  # fuselage, tail_cone, wing_fairing
  - {match: "winglet", label: winglet}         # winglet_left, winglet_right
  - {match: "wing", label: wing}               # wing_left, wing_right
  - {match: "engine|pylon|nacelle", label: engine}           # engine_*, pylon_*
  - {match: "stabilizer|fin", label: rear_stabilizer}        # vertical_, horizontal_stabilizer_*
default: drop
