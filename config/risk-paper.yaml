# The paper profile (`profile: paper`): the seven risk elements of the tethered UAV with the
# constants that reproduce the magnitudes of the paper's worked examples, and the functions that
# map each element's quantity to the probability that it makes the UAV fail at a state. The path
# risk is risk(P) = 1 - prod_i prod_k (1 - r_k) ([Xiao2020risk: the risk definition], Eq 3.7).
#
# The papers publish no constants, only the shapes ([Xiao2020risk: elements to probabilities]: proportional for action length, turn,
# tether length and contacts; a fuzzy membership converted proportionally for distance and
# visibility) and the magnitudes of their worked examples ([Xiao2020risk: elements to probabilities], Table 3.1; [Xiao2020tava: the staircase demonstration], the staircase
# per-state tables). Each constant below reproduces one of those magnitudes, as its comment
# says; [I] marks our own choice where nothing is published.
#
# What these magnitudes mean for a flight: every 0.4 m state carries at least 0.05 (a step and
# the distance element's floor) plus 0.008 per metre of tether, so in open space 2.8 m of flight
# already reads about 0.4 and 19 m about 0.998 (docs/architecture.md, "Risk profiles"). They
# reproduce the paper's figures, not a failure rate; the default is the field profile
# (config/risk-field.yaml).
#
# These values equal the paper profile compiled into tava (risk_profile(RiskProfile::kPaper) in
# src/risk/risk_model.cpp); a test keeps the two in step. Every key is written, so this file
# means the same whichever profile a reader starts from. Format: docs/formats.md, "Risk
# configuration". Angles are in degrees (keys ending in _deg), lengths in metres.

# The step, metres, that the per-state constants below describe: the staircase's 0.4 m voxels
# ([Xiao2020tava: the staircase demonstration]). On a grid of resolution h a state stands for h / calibration_step calibrated states:
# its locale and traverse risks compound as 1 - (1 - r)^(h / calibration_step), a hazard per
# metre of flight, so a finer grid does not make the same flight riskier. Action elements are
# left alone: action length already scales with the step, and a turn is an event.
calibration_step: 0.4

# The risk cap: the planner takes no step whose path risk would exceed it. At these magnitudes
# it only prunes hopeless states; a plan it stops says so ("the risk cap max_risk=0.999 limits
# the plan: ...").
max_risk: 0.999

elements:
  # Locale: clearance, the distance from the UAV's surface to the closest obstacle (its centre's
  # distance minus the flight tolerance, [Xiao2020risk: the risk universe]), metres.
  obstacle_distance:
    enabled: true
    trapezoid:
      fall: [0.0, 1.2]  # full risk at the inflated boundary, none beyond 3 voxels of 0.4 m [I]
      peak: 0.04        # the largest distance risk in the staircase tables ([Xiao2020tava: the staircase demonstration]) and [Xiao2020risk: elements to probabilities]
      base: 0.01        # the smallest: every staircase state shows at least 0.01 ([Xiao2020tava: the staircase demonstration])

  # Locale: visibility, the mean isovist length around the state ([Xiao2020risk: the risk universe]), metres.
  visibility:
    enabled: true
    trapezoid:
      fall: [1.0, 3.0]  # full risk in 1 m of free space, none in a 6 m stairwell's centre [I]
      peak: 0.04        # the largest visibility risk in the staircase tables ([Xiao2020tava: the staircase demonstration])
      base: 0.0         # the smallest: green state 7 shows 0 ([Xiao2020tava: the staircase demonstration])

  # Action: action length |s_i - s_{i-1}|, metres.
  action_length:
    enabled: true
    proportional:
      probability: 0.04  # an orthogonal 0.4 m step in the staircase tables ([Xiao2020tava: the staircase demonstration]); linear, so a
      per: 0.4           # diagonal is sqrt(2) times riskier, as [Xiao2020risk: the risk universe] asks
      cap: 1.0           # no cap: steps are at most one voxel diagonal long

  # Action: turn, the angle between consecutive actions a_{i-1} and a_i, degrees.
  turn:
    enabled: true
    proportional:
      probability: 0.02  # [Xiao2020risk: elements to probabilities]: 0.02 for a 45° and 0.04 for a 90° heading change; the staircase
      per_deg: 45        # tables print 0.05 for turns of unpublished angle (112.5° here)
      cap: 1.0           # no cap: a reversal (180°) gives 0.08

  # Traverse: tether length, static + effective, metres.
  tether_length:
    enabled: true
    proportional:
      probability: 0.04  # the staircase tables rise from 0.01 at take-off to 0.04 at about 5 m
      per: 5.0           # of tether, at the viewpoints ([Xiao2020tava: the staircase demonstration])
      cap: 1.0           # no cap: the tether's own limit bounds the length

  # Traverse: the number of tether contacts.
  contact_count:
    enabled: true
    proportional:
      probability: 0.03  # Table 3.1: 0.03 per state with one contact ([Xiao2020risk: elements to probabilities])
      per: 1
      cap: 1.0           # no cap

  # Traverse: motion singularity, the elevation above the active anchor, degrees; near 90° the
  # azimuth is undefined ([Xiao2020risk: the risk universe]). Not published: the staircase flights used position control to
  # avoid it ([Xiao2020tava: the staircase demonstration]).
  motion_singularity:
    enabled: true
    trapezoid:
      rise_deg: [70, 85]  # no risk below 70°, full risk from 85° up [I]
      peak: 0.1           # larger than any published element risk: a jump in azimuth can
      base: 0.0           # crash the UAV [I]
