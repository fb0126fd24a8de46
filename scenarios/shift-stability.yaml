# Shift stability of the codes (paper §3.2, Fig. 5) on twin frames: human-mode sessions show the
# objects; one dictionary is learned on their crops; per coder, the codes of each crop are compared
# with the codes of the same crop on a grid shifted by 2 px (Fig. 5's protocol), and the codes of
# consecutive crops at the same grid positions. bce_advantage.<coder>.* are positive when BCE is
# the more stable coder.
name: shift-stability
mode: stability
seed: 5
world:
  day: {index: 1, seed: 12}
pipeline: {coder.type: bce, dictionary.size: 128}
stability:
  coders: [vq, sc, llc, bce]
  shift: 2
  objects: [mug_2, car_1, ball_3]
  # 4 s per object: BCE's margin over LLC is about +0.01 Jaccard, and 2 s per object (half the
  # crops) measured it within its own noise (docs/scenarios.md#measured).
  seconds: 4
  frame_stride: 2
criteria:
  # Fig. 5's grid shift: BCE keeps more of its support than SC and LLC.
  - {metric: bce_advantage.sc.support_overlap, op: ">", value: 0, units: Jaccard}
  - {metric: bce_advantage.llc.support_overlap, op: ">", value: 0, units: Jaccard}
  # Consecutive frames: BCE keeps more of its support than SC, and its unit-norm codes change
  # less than LLC's. Against SC the unit-norm change is a tie once the demonstrator's hand moves
  # in the crops (docs/scenarios.md#measured), so it is reported, not asserted.
  - {metric: consecutive_bce_advantage.sc.support_overlap, op: ">", value: 0, units: Jaccard}
  - {metric: consecutive_bce_advantage.llc.normalized_msd, op: ">", value: 0}
