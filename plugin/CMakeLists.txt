# The formation stack (no Player dependency) and, in its own issue, the Player driver.
add_subdirectory(stack)
add_subdirectory(driver)
