# The OC4 DeepCwind semi-submersible of oc4-semi.yaml with the mooring of OpenFAST's regression test deck, read
# from its MoorDyn input file (validation/data/moordyn/README.md names the source). The deck's lines are 835.35 m
# long where oc4-semi.yaml has Robertson et al.'s 835.5 m; everything else about the lines is the same, so the
# statics differ by what 0.15 m of chain does (docs/validation.md, "The MoorDyn deck").
#   floatdyn statics validation/cases/oc4-semi-moordyn.yaml
#   floatdyn statics validation/cases/oc4-semi-moordyn.yaml --mooring dynamic   # the deck's 20 segments a line
extends: oc4-semi.yaml
name: OC4 DeepCwind semi-submersible, NREL 5 MW, OpenFAST's MoorDyn mooring deck
mooring:
  moordyn_file: ../data/moordyn/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat
  line_types: []            # the base's lists give way to the MoorDyn file's (extends merges maps, not lists)
  points: []
  lines: []
