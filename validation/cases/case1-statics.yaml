# Paper case 1 (Table 3): still water, static equilibrium test: platform position and line pretensions T1-T6.
# Run: floatdyn statics case1-statics.yaml (add --json for full precision: the table prints kN)
#      floatdyn check case1-statics.yaml (mass balance, stiffness, uncoupled natural periods)
# The base deck already is still water; only the name differs.
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 1 (still water, static equilibrium)
