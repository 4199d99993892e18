<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence _skipif="true">
      <Script code="x := (1 +"/>
      <SubTree ID="Sub" _successIf="y &gt;"/>
      <Precondition if="x" else="MAYBE"><AlwaysSuccess/></Precondition>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
