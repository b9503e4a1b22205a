# Free heave decay of a floating hemisphere (a = 1 m, uniform solid: mass = displaced mass, centre
# of gravity 3a/8 below the waterline), deep water, by the time-domain Rankine panel method
# directly coupled with the rigid-body equation. The summary gives the natural period and the
# logarithmic decrement; results.nc holds motion_heave(t).
# Sample run:   hydroflex run examples/motions_hemisphere_decay.yaml -o out/decay   (about 15 s)
case: motions
body: {shape: hemisphere, radius: 1.0}
dofs: [heave]
decay: {dof: heave, initial: 0.05}                # m
time: {duration: 20.0}                            # s
water: {density: 1025.0}
