<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="three">
      <Parallel success_count="5">
        <AlwaysSuccess/>
      </Parallel>
    </Repeat>
  </BehaviorTree>
</root>
