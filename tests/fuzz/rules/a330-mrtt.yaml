# Part rules for FlightGear's AI A330-MRTT (models/a330-mrtt/Models/A330-MRTT.ac,
# fetched by tools/fetch-models). The model's object names are French; see
# README.md beside this file for each part, its size and why it gets its label.
# Patterns are anchored because they are also searched in material names
# ("DefaultWhite" for every part, "transparent" for the glazing).
labels:
  # Engine pylons meet the wing, not the skin, but keep them an obstacle of
  # their own colour so they are recognisable if a pylon ever reaches the skin.
  - {name: pylon, color: [200, 120, 40], traversable: false, attached: true}
  # The flying boom under the tail cone: an attached part, so only its root
  # (where it meets the skin) stays in the grid, as an obstacle.
  - {name: refuelling_boom, color: [150, 60, 220], traversable: false, attached: true}
parts:
  # Cockpit glazing, the only object with the 'transparent' material.
  - {match: "^vitres$|^transparent$", label: window}
  # "Holes": dark recess surfaces (engine intake interiors and the cockpit
  # window frames behind the glazing). Never outer skin, and the intake part
  # would otherwise land far off the fuselage with a skin label.
  - {match: "^trous$", drop: true}
  # The whole fuselage, nose cone and tail cone included (one object).
  - {match: "^fuselage$", label: fuselage}
  # Tailplane ("ailes2" = second wings) and fin ("dérive").
  - {match: "^ailes2$", label: rear_stabilizer}
  - {match: "^derive$", label: rear_stabilizer}
  # Main wings ("ailes") and the flap-track fairings under them.
  - {match: "^ailes$|^repports$", label: wing}
  # Nacelles ("moteurs"), exhaust nozzles ("échappements") and the fan disc.
  - {match: "^moteurs$|^echappes$|^cylinder\\.006", label: engine}
  # Engine pylons ("supports").
  - {match: "^supports$", label: pylon}
  # Refuelling boom ("perche") and its nozzle.
  - {match: "^perche[12]$", label: refuelling_boom}
  # Under-wing hose-and-drogue pods live in Models/refueling/*.ac, not in the
  # main model; if they are merged in, they are engine-like obstacles.
  - {match: "^pod-(left|right)$", label: engine}
  # The trailing drogue hose and the light models: not rigid skin.
  - {match: "drogue|light|flash|beacon", drop: true}
default: drop
