<?xml version="1.0"?>
<tree BTCPP_format="4">
  <BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree>
</tree>
