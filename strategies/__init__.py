"""Proof strategies: untrusted search.  A strategy holds a claim's statement and finds the
certificate the kernel checks (:mod:`.kernel_bridge`, :mod:`.trace`); the numeric cross-check
(:mod:`.numcheck`) samples the claim's declared domain.  :mod:`.core` holds the identity,
sum, set and positivity strategies, :mod:`.rational` the rational-curve, sign and deduction ones."""
