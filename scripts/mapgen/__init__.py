"""The maps of maps/, drawn from their descriptions: one module a map, each with the
dimensions and the reasons for them. scripts/make-maps draws them all."""
