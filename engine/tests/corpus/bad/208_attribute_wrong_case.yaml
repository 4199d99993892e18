# Attributes are camelCase, as in BehaviorTree.CPP.
always_success: {_skipif: "true"}
