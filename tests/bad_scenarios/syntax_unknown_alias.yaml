# an alias without its anchor
rope: *long_rope
