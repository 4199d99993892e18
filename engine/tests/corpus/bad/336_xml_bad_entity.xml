<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AlwaysSuccess name="a&b"/>
  </BehaviorTree>
</root>
