# Hydrostatics of the DTC at full scale (the model STL of Debian's openfoam-examples times 59.407)
# at the design draught 14.5 m, level keel, sea water. The mass model of SOURCE.md is built on it.
#   hydroflex run validation/dtc_table1/hydrostatics_full_scale.yaml -o out/dtc_hydrostatics_full_scale
case: hydrostatics
hull:
  file: /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz
  format: stl
  scale: 59.407
condition: {draft: 14.5, trim_deg: 0.0}
water: {density: 1025.0}
