# equation_audit: the classifications that matter (a typo, a substantive error, a holding
# equation, a notation note) would fail these tests if they flipped; the committed
# proofs/errata.md must equal what the program generates; every test named as "checked by"
# exists; the program end to end (smoke run, byte-identical across --threads, bad input).
puma_add_analysis_test(PROGRAM equation_audit
  SOURCES test_equation_audit.cpp test_equation_audit_program.cpp
  LIBS analysis_common)
