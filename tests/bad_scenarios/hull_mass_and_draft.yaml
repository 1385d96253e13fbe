# mass and draft both set the displacement
hull:
  box: {draft_m: 2}
  mass_kg: 1.3e6
