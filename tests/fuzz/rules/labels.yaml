labels:
  - {name: pylon, color: [200, 120, 40], traversable: false, attached: true}
  - {name: antenna_base, id: 10, color: [1, 2, 3]}
parts:
  - {match: "gear|light", drop: true}
  - {match: "^fuse.*(body)?$", label: fuselage}
  - {match: pylon, label: pylon}
default: wing
