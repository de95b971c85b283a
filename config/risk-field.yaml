# The field profile (`profile: field`), tava's default: the seven risk elements of the tethered
# UAV and the functions that map each element's quantity to the probability that it makes the UAV
# fail, as hazards per metre of flight. The path risk is risk(P) = 1 - prod_i prod_k (1 - r_k)
# ([Xiao2020risk: the risk definition], Eq 3.7), the same formula as the paper profile's.
#
# Why a second profile: the paper's constants (config/risk-paper.yaml) reproduce its worked
# examples, where every 0.4 m state of a staircase path carries 0.05 or more. Summed over a
# flight that reads as no failure rate anyone would quote: 2.8 m of open flight about 0.4,
# 9 m about 0.9, and a viewpoint 34 m away unreachable. This profile keeps the papers' shapes
# ([Xiao2020risk: elements to probabilities]: proportional for action length, turn, tether length and contacts; a fuzzy membership
# for distance and visibility) and their corners where the staircase gives them, and sets the
# magnitudes so that open flight reads small and the risk gathers where clearance, visibility,
# the tether and its contacts put it.
#
# No flight statistics of tethered UAVs are published that would fix these numbers: every
# magnitude below is OUR CHOICE, and its comment says what it was chosen to give. The yardstick
# is open flight: clearance of 1 m or more, visibility of 3 m or more, no contact. 10 m of it
# from the hover point above the reel reads 0.026 (the aisle of src/plan/open_flight_test.cpp;
# docs/architecture.md, "Risk profiles", gives the figures), within the 0.05 a user could take
# for "open flight is safe".
#
# These values equal the defaults compiled into tava (RiskConfig in
# include/tava/risk/risk_model.hpp); a test keeps the two in step. Every key is written, so this
# file means the same whichever profile a reader starts from. Format: docs/formats.md, "Risk
# configuration". Angles are in degrees (keys ending in _deg), lengths in metres.

# The step, metres, that the constants below describe: 1 m, so each locale and traverse constant
# reads as a probability per metre of flight. On a grid of resolution h a state stands for
# h / calibration_step metres: its locale and traverse risks compound as
# 1 - (1 - r)^(h / calibration_step), so a finer grid does not make the same flight riskier.
# Action elements are left alone: action length already scales with the step, and a turn is an
# event.
calibration_step: 1.0

# The risk cap: the planner takes no step whose path risk would exceed it, and says so when that
# is what stops a plan ("the risk cap max_risk=0.5 limits the plan: ..."). Our choice: a flight
# more likely to fail than to succeed is no plan. Open flight stays far below it (34 m of it
# reads 0.145 in the same aisle); it binds where the hazards below pile up.
max_risk: 0.5

elements:
  # Locale: clearance, the distance from the UAV's surface to the closest obstacle (its centre's
  # distance minus the flight tolerance, [Xiao2020risk: the risk universe]), metres.
  obstacle_distance:
    enabled: true
    trapezoid:
      fall: [0.0, 1.0]  # full risk at the inflated boundary, none from 1 m of clearance on:
                        # the yardstick's open flight is clear by 1 m
      peak: 0.02        # per metre at the boundary: 20 times the flight's own 0.001, since a
                        # hover error there becomes a collision (at 0.1 m clearance, 0.018)
      base: 0.0         # open space adds nothing beyond the flight itself

  # Locale: visibility, the mean isovist length around the state ([Xiao2020risk: the risk universe]), metres.
  visibility:
    enabled: true
    trapezoid:
      fall: [1.0, 3.0]  # the paper profile's corners (the staircase tables' range, [Xiao2020tava: the staircase demonstration])
      peak: 0.01        # per metre in 1 m of free space or less: 10 times the flight's own,
                        # for what the operator and the mapping cannot see
      base: 0.0

  # Action: action length |s_i - s_{i-1}|, metres.
  action_length:
    enabled: true
    proportional:
      probability: 0.001  # per metre flown: the hazard of flight itself, so 10 m of it adds 0.01;
      per: 1.0            # linear, so a diagonal step is sqrt(2) times riskier, as [Xiao2020risk: the risk universe] asks
      cap: 1.0            # no cap: steps are at most one voxel diagonal long

  # Action: turn, the angle between consecutive actions a_{i-1} and a_i, degrees.
  turn:
    enabled: true
    proportional:
      probability: 0.0005  # per 45°, linear in the angle as the example of [Xiao2020risk]: a 90° turn costs as
      per_deg: 45          # much as 1 m of open flight, so paths do not zigzag for nothing
      cap: 1.0             # no cap: a reversal (180°) gives 0.002

  # Traverse: tether length, static + effective, metres.
  tether_length:
    enabled: true
    proportional:
      probability: 0.002  # per metre flown for every 10 m of tether paid out: a longer tether
      per: 10.0           # sags, drags and snags more. At 5 m it adds as much as the flight
                          # itself, at 30 m six times as much
      cap: 1.0            # no cap: the tether's own limit bounds the length

  # Traverse: the number of tether contacts.
  contact_count:
    enabled: true
    proportional:
      probability: 0.01  # per metre flown for each contact: ten times the flight's own, for the
      per: 1             # abrasion and the snag a wrapped edge risks
      cap: 1.0           # no cap

  # Traverse: motion singularity, the elevation above the active anchor, degrees; near 90° the
  # azimuth is undefined ([Xiao2020risk: the risk universe]).
  motion_singularity:
    enabled: true
    trapezoid:
      rise_deg: [70, 85]  # the paper profile's corners: no risk below 70°, full from 85° up
      peak: 0.02          # per metre: as high as the obstacle boundary, since a jump in azimuth
      base: 0.0           # can crash the UAV. Every flight starts straight above the reel and
                          # leaves the cone within 0.4 m (70° is 0.36 m off the vertical 1 m up)
