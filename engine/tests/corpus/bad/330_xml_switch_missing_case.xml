<root BTCPP_format="4">
  <BehaviorTree ID="Main" bb.mode="a">
    <Switch3 variable="{mode}" case_1="a" case_3="c">
      <AlwaysSuccess/>
      <AlwaysSuccess/>
      <AlwaysSuccess/>
      <AlwaysFailure/>
    </Switch3>
  </BehaviorTree>
</root>
