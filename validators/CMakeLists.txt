# vmrd::validators (named checks, findings, safe fixes) lands here.
