# The default robot of `foothold plan` (docs/planner.md): a small biped of the paper's size.
# Every key, with its default; pass a copy with your values as --robot FILE (keys left out keep
# these). Lengths in m, angles in degrees. Step limits are in the stance foot's frame: x along its
# heading, y toward the side of the foot that swings.
foot: rect:0.2x0.1          # both feet: rect:LxW (a flat sole L long, W wide) or sphere:R
stance_width_m: 0.2         # nominal distance between the feet's centres, across the heading
max_forward_m: 0.35         # the swing foot's centre at most this far ahead of the stance foot's
max_backward_m: 0.1         # ... and at most this far behind it
min_width_m: 0.12           # sideways, at least this far toward its own side
max_width_m: 0.36           # ... and at most this far
max_step_up_m: 0.18         # the swing foot lands at most this much higher than the stance foot
max_step_down_m: 0.18       # ... or this much lower
max_yaw_change_deg: 25      # its heading turned at most this much from the stance foot's
min_sole_gap_m: 0.02        # the two soles' footprints at least this far apart on the ground
swing_clearance_m: 0.18     # terrain under a swing rises at most this above the higher foothold
cost:                       # a step costs the sum of
  distance_weight: 1        #   this x the swing foot's ground distance (m)
  step_cost: 0.1            #   this, per step
  height_weight: 1          #   this x the swing foot's height change (m)
  yaw_weight: 0.1           #   this x its heading change (rad)
  score_weight: 0.2         #   this x (1 - the foothold's score)
