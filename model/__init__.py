"""The claim model every layer shares: claims, verdicts, domains (:mod:`.claim`) and the
outcome of one method (:mod:`.outcome`)."""
