<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Lfit" goal="{target}"/>
  </BehaviorTree>
  <BehaviorTree ID="Lift">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
