# (placeholder, owned by its writer)
