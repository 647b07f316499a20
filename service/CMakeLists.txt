# The advisory service and the tools around it.
