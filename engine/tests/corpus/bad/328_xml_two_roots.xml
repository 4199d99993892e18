<root BTCPP_format="4">
  <BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree>
</root>
<root BTCPP_format="4"/>
