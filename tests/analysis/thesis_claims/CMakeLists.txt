# thesis_claims: unit tests of its claim logic on synthetic runs (test_claims.cpp), of the
# stress variants (manifest, substitution, the two columns: test_variants.cpp) and
# end-to-end runs of the built binary on the ten scenario files (test_thesis_claims_program.cpp).
puma_add_analysis_test(PROGRAM thesis_claims
  SOURCES test_claims.cpp test_variants.cpp test_thesis_claims_program.cpp)
