# Three sibling targets, not a target of its own.
add_subdirectory(replicate)
add_subdirectory(compare)
add_subdirectory(tune)
