<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AlwaysSuccess/>
    <AlwaysFailure/>
  </BehaviorTree>
  <Behaviortree ID="Other"/>
</root>
