# The OC4 DeepCwind semi-submersible of oc4-semi.yaml with its platform read from RAFT's design file of the same
# semi (validation/data/raft/README.md names the source): RAFT's members (outer shape, Cd, Ca, CdEnd, CaEnd) as
# floatdyn members, and their shells, caps and ballast as rigid masses in place of the published platform mass.
# RAFT's coefficients are its own (Cd 0.8, Ca 1, CaEnd 0.6 on every member), not those oc4-semi.yaml takes from
# OpenFAST's HydroDyn deck.
#   floatdyn check validation/cases/oc4-semi-raft.yaml
extends: oc4-semi.yaml
name: OC4 DeepCwind semi-submersible, NREL 5 MW, platform from RAFT's design file
platform:
  raft_file: ../data/raft/OC4semi.yaml
  rigid_masses: []          # the base's published platform mass gives way to RAFT's shells and ballast
  members: []               # and its members to RAFT's (extends merges maps, not lists)
