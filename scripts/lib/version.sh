# Sourced by the scripts: rigid_version prints the version from Cargo.toml,
# its one source (run from the repository's root).
rigid_version() {
  sed -n 's/^version = "\(.*\)"$/\1/p' Cargo.toml | head -1
}
