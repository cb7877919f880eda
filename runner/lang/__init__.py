"""The claim-file language: ``*.claims.toml`` files (:mod:`.userclaims`) and their formula
syntax, SymPy-like and LaTeX, parsed into a neutral AST without ``eval`` (:mod:`.exprparse`)."""
