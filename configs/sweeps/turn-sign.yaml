# The Slerp turn and the target field's sign over the default, with each
# chain (docs/RESULTS.md, "The target field's sign, and the Slerp turn
# alone"): a full factorial of three two-level factors in 8 cells at the
# screen scale. The Slerp turn is the one reading of the fidelity design
# that makes random chromosomes flee against the paper chain's zealots on
# the default base; the sign is the paper's "purely attractive" target
# field (docs/MODEL.md, "Potential fields").
#
#   micro3d sweep --design configs/sweeps/turn-sign.yaml --out runs/turn-sign
sweep:
  description: the Slerp turn and the target field's sign, with each chain
  experiment: paper
  scale: screen          # configs/experiments/paper.yaml: 2 seeds, 300 random chromosomes, 50 random scenarios
factors:
  turn:
    description: Slerp turn of 5.5 degrees/s of the remaining angle (physics3D1.cpp, ent.h)
    levels:
      rate:
      slerp:
        world.yaml: {motion.turn_law: slerp}
        units.yaml: {units.FVulture.turn_rate: 5.5, units.FZealot.turn_rate: 5.5}
  target_sign:
    description: the influence-map target always attracts, with |c_13| (the paper's "purely attractive potential field")
    levels:
      gene:
      attract:
        world.yaml: {fields.target_sign: attract}
  chain:
    description: the opponent chain (baseline, or the paper's manual co-evolution)
    levels:
      baseline:
      paper:
        experiments/paper.yaml: {paper.scales.screen.chain: paper}
design:
  kind: full
