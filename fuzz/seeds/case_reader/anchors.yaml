case: water_entry
section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}
sensors:
  - {name: P1, girth: 0.05}
anchors: &a [1, 2]
alias: *a
