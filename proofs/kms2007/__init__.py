"""Claims of kms2007."""
