"""Ways out of a finding: slower steps where braking is the problem, reshaped ones where the path dips."""
